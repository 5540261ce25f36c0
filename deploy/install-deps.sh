#!/usr/bin/env bash
# Installs affmap's build and test dependencies from Debian bookworm's archive.
# Runs as root, or through sudo when not root. Safe to run more than once.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libpcl-dev libeigen3-dev liboctomap-dev
  libcpp-httplib-dev nlohmann-json3-dev libsqlite3-dev sqlite3
  libgtest-dev libgmock-dev libbenchmark-dev
  curl ca-certificates
  chromium
)
# Node.js and npm bundle the dashboard and drive its browser tests; a machine that already has
# them (e.g. from NodeSource, whose nodejs conflicts with Debian's npm) keeps its own.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  packages+=(nodejs npm)
fi

if [ "$(id -u)" -eq 0 ]; then as_root=(); else as_root=(sudo); fi

missing=()
for package in "${packages[@]}"; do
  dpkg -s "$package" >/dev/null 2>&1 || missing+=("$package")
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed" >&2
  exit 0
fi

echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -q
"${as_root[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
