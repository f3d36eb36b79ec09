#!/usr/bin/env bash
# Re-blesses the golden run logs in data/golden/: a few short simulated scans whose recorded
# inputs tests/replay/ dispatches through a fresh controller, requiring identical outputs. Run it
# only when the controller's behaviour changes on purpose, then review the diff (git diff --stat
# data/golden) and commit it with the change that caused it.
#
# usage: scripts/bless_golden.sh [path/to/linefocus] [RUN...]
#   path/to/linefocus  default build/app/linefocus
#   RUN                only these golden runs (folder names in data/golden/); default all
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
shift || true
only=("$@")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

wanted() {
  [[ ${#only[@]} -eq 0 ]] && return 0
  local r
  for r in "${only[@]}"; do [[ $r == "$1" ]] && return 0; done
  return 1
}

# The planned policies need the calibrated pause and ramps to cut or stop a move: the twin's own
# calibration, made once as 'linefocus calibrate all' makes it and kept with the golden runs.
calibration() {
  local file=data/golden/twin-calibration.yaml
  if [[ ! -e $file ]]; then
    "$bin" calibrate all --calibration "$file" --logs "$work/calibration-logs" \
      >"$work/calibration.log" 2>&1 ||
      { cat "$work/calibration.log" >&2; exit 1; }
  fi
  echo "$file"
}

bless() {
  local name=$1
  shift
  wanted "$name" || return 0
  "$bin" scan "$@" --no-cube --out "$work/$name" >"$work/$name.log" 2>&1 ||
    { cat "$work/$name.log" >&2; exit 1; }
  # A run's own scene file (kept with it) survives the folder's replacement.
  if [[ -e data/golden/$name/scene.yaml ]]; then cp "data/golden/$name/scene.yaml" "$work/$name.scene"; fi
  rm -rf "data/golden/$name"
  mkdir -p "data/golden/$name"
  if [[ -e $work/$name.scene ]]; then cp "$work/$name.scene" "data/golden/$name/scene.yaml"; fi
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
# An oracle run: the lookahead oracle decides Z from the true surface in view and the controller
# (policy oracle-driven) sends its requests as its own, so its replay checks them.
bless lego-oracle-lookahead-high scenes/lego.yaml --controller oracle-lookahead --speed high \
  --set controller.scan_length_mm=50
# The two most stateful policies, calibrated: pause-and-adjust stopping X before lego's steps at
# high speed, and planned at high speed over a fractal relief (terrain tuning set, seed 16) where
# it gives up climbs by stopping Z softly. The relief's scene file is kept in its folder.
if wanted lego-pause-and-adjust-high; then
  cal=$(calibration)
  bless lego-pause-and-adjust-high scenes/lego.yaml --controller pause-and-adjust --speed high \
    --set controller.scan_length_mm=50 --calibration "$cal"
fi
if wanted terrain16-planned-high; then
  cal=$(calibration)
  [[ -e data/golden/terrain16-planned-high/scene.yaml ]] || {
    scripts/terrain_set.sh tuning "$work/terrain" >/dev/null
    mkdir -p data/golden/terrain16-planned-high
    cp "$work/terrain/tuning-0016-fractal.yaml" data/golden/terrain16-planned-high/scene.yaml
  }
  bless terrain16-planned-high data/golden/terrain16-planned-high/scene.yaml --controller planned \
    --speed high --calibration "$cal"
fi
du -sh data/golden
