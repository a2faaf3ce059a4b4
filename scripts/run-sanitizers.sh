#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer,
# then a bounded libFuzzer run of each harness (docs/hardening.md). One clang
# build serves both: build-sanitize, -O1 with line tables, every target
# instrumented (-DUNPILE_BUILD_FUZZERS=ON), where any finding aborts the test or
# the fuzzer that made it and so fails the run.
#
# UNPILE_FUZZ_SECONDS: how long each harness is fuzzed (default 30; 0: none).
# .ci/run calls it after the main tests. Left out: the package tests (they build
# a consumer project with CMake); the tests labelled scale, scenes at the
# format's limits that check Release's time and memory (sanitized, the
# 10,000-box one alone takes 107 s; smaller scenes run the same code); and the
# Python module and the benchmarks, which are not built: the sanitizer runtime
# cannot be loaded into the Python interpreter, and the benchmarks run the
# library code that the tests run.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
cxx="${UNPILE_SANITIZE_CXX:-clang++-14}"
harnesses=(scene_reader hull sat contacts statics cloud_reader)
command -v "$cxx" >/dev/null || { echo "run-sanitizers: needs $cxx (scripts/install-deps.sh installs clang-14)" >&2; exit 1; }
# In unity batches, as scripts/run-tests.sh builds: less than half the time.
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1" -DCMAKE_CXX_FLAGS="-fno-omit-frame-pointer" \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_UNITY_BUILD=ON -DUNPILE_BUILD_FUZZERS=ON -DUNPILE_BUILD_PYTHON=OFF \
  -DUNPILE_BUILD_BENCHMARKS=OFF ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER}
cmake --build build-sanitize -j"$jobs"
# detect_leaks: a leak is a finding too. halt_on_error with -fno-sanitize-recover
# makes the first report fail its test.
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir build-sanitize --output-on-failure -j"$jobs" --timeout 900 -E '^package\.' -LE scale

# Fuzzing: each harness starts from its corpus and runs for a bounded time, as
# many at once as there are cores; a crash, a leak, a sanitizer report or a
# failed check stops it with the input saved in build-sanitize/artifacts/ (add
# it to the corpus once fixed).
fuzz_seconds="${UNPILE_FUZZ_SECONDS:-30}"
[ "$fuzz_seconds" -gt 0 ] || exit 0
mkdir -p build-sanitize/artifacts
fuzz_one() {
  local h="$1" found status=0
  found="$(mktemp -d)"  # new inputs of this run; the committed corpus is only read
  build-sanitize/bin/fuzz_"$h" -max_total_time="$fuzz_seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix=build-sanitize/artifacts/"$h"- "$found" tests/fuzz/corpus/"$h" > "$found.log" 2>&1 || status=$?
  { echo "== fuzz_$h"; tail -n 12 "$found.log"; } | flock build-sanitize/artifacts -c cat  # one report at a time
  rm -rf "$found" "$found.log"
  [ "$status" -eq 0 ] || { echo "run-sanitizers: fuzz_$h found a failure (build-sanitize/artifacts/)" >&2; return 1; }
}
export -f fuzz_one
export fuzz_seconds
# xargs waits for every harness and exits non-zero when any failed.
printf '%s\n' "${harnesses[@]}" | xargs -P "$jobs" -I{} bash -c 'fuzz_one "$1"' _ {}
