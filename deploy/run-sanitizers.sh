#!/usr/bin/env bash
# Builds build-san/ with -DAFFMAP_SANITIZE=ON (AddressSanitizer + UndefinedBehaviorSanitizer,
# RelWithDebInfo) and runs the unit tests of the modules that need no PCL, plus the replay of the
# committed fuzz seeds. Fails on any test failure and on any sanitizer finding (leaks included).
# Environment: AFFMAP_SAN_BUILD_DIR (build-san), AFFMAP_JOBS (2), AFFMAP_SAN_WITH_PCL=1 to add
# pipeline_test and service_test (they compile PCL: much longer; see docs/reliability.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/install-deps.sh
build_dir=${AFFMAP_SAN_BUILD_DIR:-build-san}
tests=(core_test cloud_io_test grouping_test learning_test synth_test store_test map_test
       schema_test schema_table2_test plugin_host_test fuzz_replay_test)
if [ "${AFFMAP_SAN_WITH_PCL:-0}" = 1 ]; then tests+=(pipeline_test service_test); fi

start=$(date +%s)
# -fno-sanitize-recover=undefined: every UB finding stops the test, whatever UBSAN_OPTIONS says.
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAFFMAP_SANITIZE=ON \
  -DAFFMAP_BUILD_TESTS=ON -DAFFMAP_BUILD_BENCH=OFF \
  -DCMAKE_CXX_FLAGS="-fno-sanitize-recover=undefined" -DCMAKE_C_FLAGS="-fno-sanitize-recover=undefined" \
  >/dev/null
known=$(cmake --build "$build_dir" --target help | sed -n 's/^\.\.\. \([A-Za-z0-9_]*\).*/\1/p')
present=()
for t in "${tests[@]}"; do
  if grep -qx "$t" <<<"$known"; then present+=("$t"); else echo "run-sanitizers: no target $t" >&2; fi
done
cmake --build "$build_dir" -j"${AFFMAP_JOBS:-2}" --target "${present[@]}"
built=$(date +%s)
echo "run-sanitizers: built ${#present[@]} tests in $((built - start)) s" >&2

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:strict_init_order=1:check_initialization_order=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
failed=()
for t in "${present[@]}"; do
  log=$build_dir/tests/$t.san.log
  t0=$(date +%s)
  if (cd "$build_dir/tests" && "./$t" --gtest_brief=1) >"$log" 2>&1; then result=ok; else result=FAILED; fi
  # A report can come with exit 0 (e.g. from a child process); count it as a finding too.
  if grep -qE 'ERROR: (Address|Leak)Sanitizer|runtime error:' "$log"; then result=FAILED; fi
  printf 'run-sanitizers: %-20s %-6s %4d s\n' "$t" "$result" "$(($(date +%s) - t0))" >&2
  if [ "$result" != ok ]; then
    failed+=("$t")
    grep -E -A30 'ERROR: (Address|Leak)Sanitizer|runtime error:|\[  FAILED  \]' "$log" | head -80 >&2
  fi
done
echo "run-sanitizers: tests ran in $(($(date +%s) - built)) s; logs in $build_dir/tests/*.san.log" >&2
if [ ${#failed[@]} -gt 0 ]; then
  echo "run-sanitizers: FAILED: ${failed[*]}" >&2
  exit 1
fi
echo "run-sanitizers: ${#present[@]} test binaries clean under ASan + UBSan" >&2
