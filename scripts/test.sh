#!/usr/bin/env bash
# One command for a fresh Debian 12 machine: install what is missing, build
# (warnings as errors) and run every test through CTest, in three builds:
#   release  — Release, every test                          (build/release)
#   asan     — AddressSanitizer + UBSan, every test          (build/asan)
#   tsan     — ThreadSanitizer, the multithreaded tests      (build/tsan)
# and a fourth stage, the glTF importer's libFuzzer target for 120 s (build/fuzz,
# clang; a crash, leak or hang fails it, the input is kept in build/fuzz/tests/fuzz/crashes).
#
#   scripts/test.sh                 all four (what CI runs)
#   scripts/test.sh --quick         the Release build only
#   scripts/test.sh --fuzz          the fuzz stage only
#   scripts/test.sh [--quick] -- ARGS   extra ctest arguments, e.g. -- -R rasterizer
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
quick=0
fuzz_only=0
ctest_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --fuzz) fuzz_only=1 ;;
    --) shift; ctest_args=("$@"); break ;;
    *) ctest_args+=("$1") ;;
  esac
  shift
done

"$root/scripts/install-deps.sh"
jobs="$(nproc)"

run() { # name, ctest filter (may be empty), build targets (may be empty), cmake arguments...
  local name="$1" filter="$2" targets="$3"; shift 3
  local build="$root/build/$name"
  echo "== $name: configure and build"
  cmake -S "$root" -B "$build" -G Ninja -DTESSERA_WARNINGS_AS_ERRORS=ON "$@"
  local t=()
  [ -n "$targets" ] && t=(--target $targets)
  cmake --build "$build" --parallel "$jobs" "${t[@]}"
  echo "== $name: ctest"
  local f=()
  [ -n "$filter" ] && f=(-R "$filter")
  (cd "$build" && ctest --output-on-failure --parallel "$jobs" --timeout 900 "${f[@]}" "${ctest_args[@]}")
}

fuzz() { # only the fuzzer, with clang; everything it links is instrumented (cmake/ProjFuzz.cmake)
  local build="$root/build/fuzz"
  echo "== fuzz: configure and build (clang, libFuzzer + ASan + UBSan)"
  # -O1 with line tables: quick to compile, fast enough to fuzz, stack traces with lines.
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug \
    "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -gline-tables-only" \
    -DTESSERA_WARNINGS_AS_ERRORS=ON -DTESSERA_FUZZ=ON -DTESSERA_BUILD_TESTS=OFF -DTESSERA_BUILD_SAMPLES=OFF \
    -DTESSERA_BUILD_BENCHMARKS=OFF -DTESSERA_BUILD_EXAMPLES=OFF -DTESSERA_BUILD_TOOLS=OFF \
    -DTESSERA_MESA_REFERENCE=OFF
  cmake --build "$build" --parallel "$jobs" --target tessera-fuzz-gltf
  "$root/scripts/fuzz-gltf.sh" "$build" 120
}

if [ "$fuzz_only" -eq 1 ]; then
  fuzz
  exit 0
fi

run release "" "" -DCMAKE_BUILD_TYPE=Release
if [ "$quick" -eq 0 ]; then
  # halt_on_error: a sanitizer report fails the test that caused it.
  export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1" UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
  # Sanitizer builds use -O1 -g: quick to compile, still fast enough to run.
  san=(-DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g" -DTESSERA_BUILD_BENCHMARKS=OFF)
  run asan "" "" "${san[@]}" -DTESSERA_ASAN=ON -DTESSERA_UBSAN=ON
  # The tests that run the tile workers; the loaders are single-threaded and their
  # uninstrumented dependencies (OpenImageIO) would only add noise.
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
  run tsan "^(rasterizer|render|stability):" "rasterizer_tests render_tests stability_tests" \
      "${san[@]}" -DTESSERA_TSAN=ON
  fuzz
fi
