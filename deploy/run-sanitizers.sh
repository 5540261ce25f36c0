#!/usr/bin/env bash
# Builds build-san/ with clang, AddressSanitizer and UndefinedBehaviorSanitizer (-O1, line tables;
# deploy/clang-sanitizer-build.sh, shared with deploy/run-fuzz.sh) and runs every unit test, the
# replay of the committed fuzz seeds and the integration tests that drive a sanitized affmapd over
# loopback (API, hostile input, limits, auth, plugins, the shared data files, durability, models).
# Fails on any test failure and on any sanitizer finding (leaks included) of a test or of a server
# it started: every report goes to a file in build-san/sanitizer-reports/.
# The reliability suite (kill -9, disk full, concurrency, soak) is left to the Release build:
# its timings and process kills are what it tests, not memory errors.
# The test binaries are every one tests/CMakeLists.txt registers without NOT_SANITIZED, as the
# configure step lists them in build-san/sanitized-tests.txt.
# Environment: AFFMAP_SAN_BUILD_DIR (build-san), AFFMAP_JOBS (2), AFFMAP_SAN_TESTS (a
# space-separated subset of those binaries), AFFMAP_SAN_PARALLEL (binaries run at once, 2).
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
source deploy/clang-sanitizer-build.sh
ensure_clang_sanitizers
build_dir=${AFFMAP_SAN_BUILD_DIR:-build-san}

start=$(date +%s)
configure_clang_sanitizer_build "$build_dir"
mapfile -t all_tests < <(grep -v '^$' "$build_dir/sanitized-tests.txt")
read -r -a tests <<<"${AFFMAP_SAN_TESTS:-${all_tests[*]}}"
known=$(cmake --build "$build_dir" --target help | sed -n 's/^\.\.\. \([A-Za-z0-9_]*\).*/\1/p')
present=()
for t in "${tests[@]}"; do
  if grep -qx "$t" <<<"$known"; then present+=("$t"); else echo "run-sanitizers: no target $t" >&2; fi
done
# The API tests also fetch the dashboard that affmapd serves from build-san/web.
extra=()
if grep -qx affmap_web <<<"$known"; then extra+=(affmap_web); fi
cmake --build "$build_dir" -j"${AFFMAP_JOBS:-2}" --target "${present[@]}" "${extra[@]}"
built=$(date +%s)
echo "run-sanitizers: built ${#present[@]} tests in $((built - start)) s" >&2

reports=$(cd "$build_dir" && pwd)/sanitizer-reports
rm -rf "$reports" && mkdir -p "$reports"
asan_options=${ASAN_OPTIONS:-detect_leaks=1:strict_init_order=1:check_initialization_order=1}
ubsan_options=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# The accuracy floors replay the whole pipeline on 66 scenes (2 min under ASan) and check figures,
# not memory: the Release run has them, and affmapd_data_test feeds the same data through here.
gtest_filter='-SharedData/AccuracyFloorTest.*'
# Runs test binary $1 and writes ok or FAILED to its .san.result file; never fails itself.
run_one() {
  local t=$1 log=$build_dir/tests/$1.san.log result t0 found
  t0=$(date +%s)
  # The test and every affmapd it starts write their reports to $reports/<test>.<kind>.<pid>.
  if (cd "$build_dir/tests" &&
    ASAN_OPTIONS="$asan_options:log_path=$reports/$t.asan" \
      UBSAN_OPTIONS="$ubsan_options:log_path=$reports/$t.ubsan" \
      "./$t" --gtest_brief=1 --gtest_filter="$gtest_filter") >"$log" 2>&1; then
    result=ok
  else
    result=FAILED
  fi
  # A report can come with exit 0 (e.g. from a child process); count it as a finding too.
  found=$(find "$reports" -name "$t.*" -size +0 | sort)
  if [ -n "$found" ]; then result=FAILED; fi
  echo "$result" >"$build_dir/tests/$t.san.result"
  printf 'run-sanitizers: %-24s %-6s %4d s\n' "$t" "$result" "$(($(date +%s) - t0))" >&2
}
# Two binaries at a time, as ctest -j2 runs the Release suite: the servers they start take free
# loopback ports.
parallel=${AFFMAP_SAN_PARALLEL:-2}
if ! [[ $parallel =~ ^[1-9][0-9]*$ ]]; then
  echo "run-sanitizers: AFFMAP_SAN_PARALLEL must be a whole number >= 1, not '$parallel'" >&2
  exit 2
fi
# The slowest binaries start first, so that the rest fill the other slot meanwhile.
slow_first=(map_test pipeline_test affmapd_lifecycle_test affmapd_api_test)
ordered=()
for t in "${slow_first[@]}"; do
  if [[ " ${present[*]} " == *" $t "* ]]; then ordered+=("$t"); fi
done
for t in "${present[@]}"; do
  if [[ " ${slow_first[*]} " != *" $t "* ]]; then ordered+=("$t"); fi
done
for t in "${ordered[@]}"; do
  rm -f "$build_dir/tests/$t.san.result"
  run_one "$t" &
  while [ "$(jobs -rp | wc -l)" -ge "$parallel" ]; do wait -n || true; done
done
wait
failed=()
for t in "${present[@]}"; do
  if [ "$(cat "$build_dir/tests/$t.san.result" 2>/dev/null)" != ok ]; then
    failed+=("$t")
    grep -E -A20 '\[  FAILED  \]' "$build_dir/tests/$t.san.log" | head -60 >&2 || true
    for report in $(find "$reports" -name "$t.*" -size +0 | sort); do
      echo "--- $report" >&2
      head -60 "$report" >&2
    done
  fi
done
echo "run-sanitizers: tests ran in $(($(date +%s) - built)) s; logs in $build_dir/tests/*.san.log" >&2
if [ ${#failed[@]} -gt 0 ]; then
  echo "run-sanitizers: FAILED: ${failed[*]}" >&2
  exit 1
fi
echo "run-sanitizers: ${#present[@]} test binaries clean under ASan + UBSan" >&2
