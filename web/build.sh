#!/bin/sh
# Builds the affmap dashboard into one folder that affmapd serves at /.
# usage: web/build.sh [OUT_DIR]   (default: web/dist)
# Installs the locked npm packages (three, esbuild, playwright-core) with `npm ci` when
# node_modules is missing or older than package-lock.json, then bundles src/main.js with esbuild
# and copies index.html, style.css and favicon.svg. Everything is bundled: no CDN, works offline.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
out=${1:-"$here/dist"}
mkdir -p "$out"
out=$(cd "$out" && pwd)
cd "$here"
if [ ! -x node_modules/.bin/esbuild ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  npm ci --no-audit --no-fund --loglevel=error
fi
node_modules/.bin/esbuild src/main.js --bundle --format=esm --target=es2020 --minify \
  --sourcemap --legal-comments=linked --log-level=warning --outfile="$out/app.js"
cp index.html style.css favicon.svg "$out/"
echo "affmap dashboard built in $out"
