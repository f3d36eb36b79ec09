#!/usr/bin/env bash
# Re-blesses the golden run logs in data/golden/: a few short simulated scans whose recorded
# inputs tests/replay/ dispatches through a fresh controller, requiring identical outputs. Run it
# only when the controller's behaviour changes on purpose, then review the diff (git diff --stat
# data/golden) and commit it with the change that caused it.
#
# usage: scripts/bless_golden.sh [path/to/linefocus]     (default build/app/linefocus)
#
# Each golden run keeps config.yaml and events.jsonl (all replay needs) and refocus.csv (for
# people). Scene paths are recorded relative to the repository; replay does not read the scene.
set -euo pipefail
# --help: the comment at the top of this file, without its '#'.
if [[ ${1:-} == -h || ${1:-} == --help ]]; then
  awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"
  exit 0
fi
cd "$(dirname "$0")/.."
bin=${1:-build/app/linefocus}
[[ -x $bin ]] || { echo "bless_golden.sh: $bin not found: build first" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

bless() {
  local name=$1
  shift
  "$bin" scan "$@" --no-cube --out "$work/$name" >"$work/$name.log" 2>&1 ||
    { cat "$work/$name.log" >&2; exit 1; }
  rm -rf "data/golden/$name"
  mkdir -p "data/golden/$name"
  cp "$work/$name/config.yaml" "$work/$name/events.jsonl" "$work/$name/refocus.csv" \
    "data/golden/$name/"
  echo "blessed data/golden/$name ($(wc -l <"data/golden/$name/events.jsonl") records)"
}

# The table (no adjustment expected), the LEGO steps bit-faithful to the thesis code, and the LEGO
# at high speed with correct arithmetic (scan cut to 50 mm to stay small).
bless flat-thesis-normal scenes/flat.yaml --controller thesis
bless lego-thesis-compat-normal scenes/lego.yaml --controller thesis-compat
bless lego-thesis-high scenes/lego.yaml --controller thesis --speed high \
  --set controller.scan_length_mm=50
du -sh data/golden
