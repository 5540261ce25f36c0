#!/usr/bin/env bash
# Installs the dependencies, builds affmap and runs the main job on the embedded default: it
# generates an office scene with `affmap synth`, then predicts its affordances with the committed
# default model and prints the liftable candidates. Needs nothing outside this checkout.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
build_dir=${AFFMAP_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build_dir" -j"${AFFMAP_JOBS:-2}" --target affmap
out=${AFFMAP_DEMO_DIR:-out/demo}
"$build_dir/bin/affmap" demo --out "$out"
