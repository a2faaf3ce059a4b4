#!/usr/bin/env bash
# The C++ tests under AddressSanitizer and UndefinedBehaviorSanitizer
# (docs/hardening.md): a build of its own in build-sanitize (-O1 -g), where any
# finding aborts the test that made it and so fails the run. Then, with clang, a
# bounded libFuzzer run of each harness (UNPILE_FUZZ_SECONDS each).
#
#   scripts/run-sanitizers.sh          the library's unit tests and the fuzz corpora,
#                                      without the CLI
#   scripts/run-sanitizers.sh --all    every C++ test program, the CLI's included
#
# UNPILE_FUZZ_SECONDS defaults to 30, and to 0 (no libFuzzer run) with CI=true.
# Not part of .ci/run: its own build would take CI past 30 minutes. The Python
# module, the benchmarks and the package tests are left out: they run the same
# library code as the main suite, and the sanitizer runtime is not loaded into
# the Python interpreter.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g"
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DUNPILE_BUILD_PYTHON=OFF -DUNPILE_BUILD_BENCHMARKS=OFF ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER}
if [ "${1:-}" = "--all" ]; then
  cmake -S . -B build-sanitize -DUNPILE_TESTS_BUILD_CLI=ON
  cmake --build build-sanitize -j"$jobs"
  skip='^(package|schema)\.'
else
  # The library's test programs and the fuzz corpus replays; the CLI, Bullet's
  # simulations, the learners and the exchange formats are left to --all.
  targets=(core_tests geometry_tests scene_tests io_tests refine_tests contacts_tests statics_tests
           decision_tests sensing_tests worlds_tests)
  for h in scene_reader hull sat contacts statics cloud_reader; do targets+=(fuzz_replay_"$h"); done
  cmake -S . -B build-sanitize -DUNPILE_TESTS_BUILD_CLI=OFF  # the tests that run the CLI are left out below
  cmake --build build-sanitize -j"$jobs" --target "${targets[@]}"
  skip='_NOT_BUILT|^(package|schema|view|plots|cli)\.|^Cli\.'
fi
# detect_leaks: a leak is a finding too. halt_on_error with -fno-sanitize-recover
# makes the first report fail its test.
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir build-sanitize --output-on-failure -j"$jobs" --timeout 900 -E "$skip"

# Fuzzing (clang's libFuzzer): each harness starts from its corpus and runs for
# a bounded time; a crash, a leak, a sanitizer report or a failed check stops it
# with the input saved in build-fuzz/artifacts/ (add it to the corpus once fixed).
default_fuzz_seconds=30
[ "${CI:-}" = "true" ] && default_fuzz_seconds=0
fuzz_seconds="${UNPILE_FUZZ_SECONDS:-$default_fuzz_seconds}"
fuzz_cxx="${UNPILE_FUZZ_CXX:-clang++-14}"
[ "$fuzz_seconds" -gt 0 ] || exit 0
if ! command -v "$fuzz_cxx" >/dev/null; then
  echo "run-sanitizers: no $fuzz_cxx, fuzzing skipped" >&2
  exit 1
fi
harnesses=(scene_reader hull sat contacts statics cloud_reader)
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$fuzz_cxx" -DUNPILE_BUILD_FUZZERS=ON \
  -DUNPILE_BUILD_PYTHON=OFF -DUNPILE_BUILD_BENCHMARKS=OFF ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER}
cmake --build build-fuzz -j"$jobs" --target "${harnesses[@]/#/fuzz_}"
mkdir -p build-fuzz/artifacts
for h in "${harnesses[@]}"; do
  found="$(mktemp -d)"  # new inputs of this run; the committed corpus is only read
  build-fuzz/bin/fuzz_"$h" -max_total_time="$fuzz_seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix=build-fuzz/artifacts/"$h"- "$found" tests/fuzz/corpus/"$h" 2>&1 | tail -n 12
  rm -rf "$found"
done
