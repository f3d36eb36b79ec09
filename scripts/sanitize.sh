#!/usr/bin/env bash
# Builds the test suite with AddressSanitizer, UndefinedBehaviorSanitizer and float-cast-overflow
# (a double converted to an integer it does not fit, which -fsanitize=undefined leaves out in GCC)
# into build-sanitize/, and runs the unit, hw, replay and fidelity tests there. Any report stops the
# test that caused it, so a clean run is a passing ctest. Needs what scripts/setup.sh installs.
#
# usage: scripts/sanitize.sh [CTEST_ARGS...]
#   scripts/sanitize.sh            build and run those labels
#   scripts/sanitize.sh -R Replay  extra arguments go to ctest
set -euo pipefail
# --help: the comment at the top of this file, without its '#'.
if [[ ${1:-} == -h || ${1:-} == --help ]]; then
  awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"
  exit 0
fi
cd "$(dirname "$0")/.."
build=build-sanitize
sanitizers="-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLF_BUILD_BENCH=OFF \
  -DCMAKE_CXX_FLAGS="$sanitizers -fno-omit-frame-pointer" \
  -DCMAKE_EXE_LINKER_FLAGS="$sanitizers" >/dev/null
cmake --build "$build" -j "$(nproc)"
# detect_leaks: a leak fails the test as any other report does.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir "$build" -L '^(unit|hw|replay|fidelity)$' --output-on-failure -j "$(nproc)" "$@"
