#!/usr/bin/env bash
# Runs tessera-fuzz-gltf (a TESSERA_FUZZ=ON build, see tests/fuzz/CMakeLists.txt)
# for a bounded time and fails on any crash, sanitizer report, leak, timeout or
# out-of-memory. The input that failed is kept as BUILD/tests/fuzz/crashes/<kind>-<hash>;
# reproduce with: BUILD/tests/fuzz/tessera-fuzz-gltf BUILD/tests/fuzz/crashes/<file>
#
#   scripts/fuzz-gltf.sh BUILD [SECONDS]     default 120 seconds (what CI runs)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:?usage: fuzz-gltf.sh BUILD [SECONDS]}" && pwd)"
seconds="${2:-120}"
dir="$build/tests/fuzz"
mkdir -p "$dir/corpus" "$dir/crashes"
echo "== fuzz: tessera-fuzz-gltf for ${seconds}s ($(ls "$dir/seeds" | wc -l) seeds, $(ls "$dir/corpus" | wc -l) inputs kept from earlier runs)"
status=0
# Known leaks in uninstrumented libraries (each entry says why).
export LSAN_OPTIONS="suppressions=$root/tests/fuzz/lsan-oiio.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
# corpus/ first: libFuzzer adds the inputs it finds there; seeds/ is only read.
# -timeout: one input taking longer is a hang; -rss_limit_mb also caps single
# allocations (malloc_limit_mb defaults to it); leaks are reported (detect_leaks).
"$dir/tessera-fuzz-gltf" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
  -dict="$root/tests/fuzz/gltf.dict" -artifact_prefix="$dir/crashes/" -print_final_stats=1 \
  "$dir/corpus" "$dir/seeds" || status=$?
if [ "$status" -ne 0 ]; then
  echo "== fuzz: FAILED (exit $status); the input is in $dir/crashes/:" >&2
  ls -l "$dir/crashes" >&2
  exit 1
fi
echo "== fuzz: no crash, leak or timeout in ${seconds}s"
