#!/usr/bin/env bash
# Writes the 50 scene files of a terrain evaluation set into DIR (scenes/README.md, "Terrain
# sets"): the tuning set, seeds 1-50, on which constants may be chosen, or the held-out set,
# seeds 1001-1050, which is only evaluated to report. Each file is scenes/terrain/template.yaml
# with its seed and its kind, the five kinds in turn (seed 1 fractal, 2 scarps, 3 plateaus,
# 4 tile, 5 dome, 6 fractal, ...), named SET-SEED-KIND.yaml. Then, for example:
#
#   scripts/terrain_set.sh tuning /tmp/tuning
#   build/app/linefocus compare /tmp/tuning/*.yaml --controllers thesis,planned,oracle
#
# usage: scripts/terrain_set.sh tuning|heldout DIR
#
# A file already in DIR is left alone when it is the same and refused (exit 1) when it differs.
set -euo pipefail
# --help: the comment at the top of this file, without its '#'.
if [[ ${1:-} == -h || ${1:-} == --help ]]; then
  awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"
  exit 0
fi
cd "$(dirname "$0")/.."
usage() {
  echo "usage: scripts/terrain_set.sh tuning|heldout DIR" >&2
  exit 2
}
[[ $# -eq 2 ]] || usage
case $1 in
  tuning) first=1 ;;
  heldout) first=1001 ;;
  *) usage ;;
esac
set_name=$1
dir=$2
[[ $dir = /* ]] || dir="$OLDPWD/$dir"  # relative to where the script was called from
template=scenes/terrain/template.yaml
kinds=(fractal scarps plateaus tile dome)
mkdir -p "$dir"
tmp=$(mktemp "$dir/.terrain_set.XXXXXX")
trap 'rm -f "$tmp"' EXIT
for ((seed = first; seed < first + 50; ++seed)); do
  kind=${kinds[$(((seed - 1) % 5))]}
  out=$(printf '%s/%s-%04d-%s.yaml' "$dir" "$set_name" "$seed" "$kind")
  sed -e "s/^description: .*/description: \"terrain $set_name set: seed $seed, kind $kind (scenes\/README.md, terrain sets)\"/" \
    -e "s/^  kind: .*/  kind: $kind/" -e "s/^  seed: .*/  seed: $seed/" "$template" >"$tmp"
  grep -q "^  seed: $seed\$" "$tmp" && grep -q "^  kind: $kind\$" "$tmp" ||
    { echo "terrain_set.sh: $template has no '  kind:' or '  seed:' line" >&2; exit 1; }
  if [[ -e $out ]]; then
    cmp -s "$tmp" "$out" || { echo "terrain_set.sh: $out exists and differs: not replaced" >&2; exit 1; }
  else
    cp "$tmp" "$out"
  fi
done
echo "wrote the $set_name set (seeds $first-$((first + 49))) into $dir"
