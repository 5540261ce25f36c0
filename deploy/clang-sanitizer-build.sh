# Sourced by deploy/run-sanitizers.sh and deploy/run-fuzz.sh: one clang build folder shared by
# both, so that CI compiles the PCL-free libraries once for the sanitizer test run and the fuzzers.
# Every file is built with AddressSanitizer + UndefinedBehaviorSanitizer (no recovery: each UB
# finding stops the process); the parsers' libraries also get libFuzzer's coverage hooks.
# -O1 with line tables only: quick to compile, fast enough to run, stack traces name lines.

# Installs clang and its sanitizer/libFuzzer runtimes when a fuzzer does not link yet.
ensure_clang_sanitizers() {
  if command -v clang++ >/dev/null 2>&1 && clang_fuzzer_links; then return 0; fi
  local as_root=()
  if [ "$(id -u)" -ne 0 ]; then as_root=(sudo); fi
  echo "clang-sanitizer-build: installing clang and libclang-rt-dev" >&2
  export DEBIAN_FRONTEND=noninteractive
  "${as_root[@]}" apt-get update -q
  "${as_root[@]}" apt-get install -y -q --no-install-recommends clang libclang-rt-dev
  clang_fuzzer_links || { echo "clang-sanitizer-build: clang++ -fsanitize=fuzzer does not link" >&2; return 1; }
}

# True when clang++ links a libFuzzer target with ASan and UBSan (clang-14 only recommends the
# runtime package, libclang-rt-14-dev).
clang_fuzzer_links() {
  local probe ok=0
  probe=$(mktemp -d)
  printf '%s\n' '#include <cstddef>' '#include <cstdint>' \
    'extern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }' >"$probe/p.cpp"
  clang++ -fsanitize=fuzzer,address,undefined "$probe/p.cpp" -o "$probe/p" >/dev/null 2>&1 || ok=1
  rm -rf "$probe"
  return $ok
}

# Configures folder $1 (tests, fuzzers and the dashboard on, benchmarks off).
configure_clang_sanitizer_build() {
  local build_dir=$1 flags="-O1 -gline-tables-only -fno-sanitize-recover=undefined"
  cmake -S . -B "$build_dir" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="$flags" -DAFFMAP_SANITIZE=ON -DAFFMAP_FUZZ=ON \
    -DAFFMAP_BUILD_TESTS=ON -DAFFMAP_BUILD_BENCH=OFF -DAFFMAP_BUILD_WEB=ON >/dev/null
}
