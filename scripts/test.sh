#!/usr/bin/env bash
# Installs what is missing (scripts/setup.sh, as root), builds, and runs the whole test suite
# with ctest in build/; CI runs exactly this.
#
# usage: scripts/test.sh
set -euo pipefail
# --help: the comment at the top of this file, without its '#'.
if [[ ${1:-} == -h || ${1:-} == --help ]]; then
  awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"
  exit 0
fi
cd "$(dirname "$0")/.."
./scripts/setup.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
