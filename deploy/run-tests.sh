#!/usr/bin/env bash
# Installs the dependencies, builds affmap (Release, build/) and runs the whole test suite.
# Tests that need ../shared/data read it when it is beside the checkout and skip when not.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
build_dir=${AFFMAP_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build_dir" -j"${AFFMAP_JOBS:-2}"
cd "$build_dir"
ctest --output-on-failure -j2 --timeout 900
