#!/bin/bash
# The unmodelled-terrain robustness sweeps: how many runs of a family stand.
# One seed says little on terrain: a change that saves one run often loses
# another (docs/unmodelled-terrain.md), so compare counts over whole families.
#   host_sim/terrain_sweep.sh WBC_SIM FAMILY [FIRST_SEED LAST_SEED] [-- extra wbc-sim options]
# FAMILY:
#   steps   the step family: walk_step_up on seeds 1-10 and six other steps
#           (1 cm at 0.30, 0.35, 0.45, 0.50 m, 1.5 cm and 2 cm at 0.40 m) on
#           seeds 1-6: 46 runs
#   unseen  nine terrains the step family's rules were not chosen on (steps
#           at 0.25 / 0.60 m, a step down, two steps up, three 1 cm boxes,
#           static debris 5-15 mm high, a step at 1.0 s/step) on seeds 1-6: 54 runs
#   boxes   walk_debris_box's 1 cm box (issue 8's debris box, 0.4 m long)
#           moved: its near edge at x = 0.25, 0.30, ..., 0.70 m instead of
#           0.40, each a copy in OUT, on seeds 1-3: 30 runs
# FIRST_SEED LAST_SEED replace the family's seeds (fresh seeds: 7 9).
# JOBS (environment, default 2) runs that many at once; OUT (default a
# temporary directory, removed) keeps each run's output as OUT/<scenario>-s<seed>.
# A run that ends in an error (wbc-sim's exit status 1: a bad option, a bad
# file) is reported as such and makes the script fail; a fall is exit 2.
# e.g. host_sim/terrain_sweep.sh build/host/bin/wbc-sim unseen -- --controller-config /tmp/c.yaml
set -euo pipefail
usage() {
  echo "usage: $0 WBC_SIM steps|unseen|boxes [FIRST_SEED LAST_SEED] [-- wbc-sim options]" >&2
  exit 2
}
[[ $# -ge 2 ]] || usage
here=$(CDPATH='' cd -- "$(dirname -- "$0")" && pwd)
sim=$1 family=$2
shift 2
[[ -x $sim ]] || { echo "$0: $sim is not an executable" >&2; exit 2; }
first="" last=""
if [[ $# -gt 0 && $1 != -- ]]; then
  [[ $# -ge 2 && $1 =~ ^[0-9]+$ && $2 =~ ^[0-9]+$ && $1 -le $2 ]] || usage
  first=$1 last=$2
  shift 2
fi
if [[ $# -gt 0 ]]; then
  [[ $1 == -- ]] || usage
  shift
fi
scen=$here/scenarios terr=$here/scenarios/terrain
case $family in
  steps) family_runs=("$scen/walk_step_up.yaml" 1 10 "$terr/step_1cm_at_0.30.yaml" 1 6
                      "$terr/step_1cm_at_0.35.yaml" 1 6 "$terr/step_1cm_at_0.45.yaml" 1 6
                      "$terr/step_1cm_at_0.50.yaml" 1 6 "$terr/step_1.5cm_at_0.40.yaml" 1 6
                      "$scen/walk_step_up_2cm.yaml" 1 6) ;;
  unseen) family_runs=("$terr/fast_step_up.yaml" 1 6 "$terr/stairs_up_2x1cm.yaml" 1 6
                       "$terr/step_down_1cm.yaml" 1 6 "$terr/step_1cm_at_0.25.yaml" 1 6
                       "$terr/step_1cm_at_0.60.yaml" 1 6 "$terr/walk_debris.yaml" 1 6
                       "$terr/box_1cm_0.30_long.yaml" 1 6 "$scen/walk_debris_box.yaml" 1 6
                       "$terr/box_1cm_0.50_long.yaml" 1 6) ;;
  boxes) ;;
  *) usage ;;
esac
out=${OUT:-}
if [[ -z $out ]]; then
  out=$(mktemp -d)
  trap 'rm -rf "$out"' EXIT
fi
mkdir -p "$out"
if [[ $family == boxes ]]; then
  box=$scen/walk_debris_box.yaml
  grep -qF 'start_x: 0.4}' "$box" && grep -qx 'name: walk_debris_box' "$box" ||
    { echo "$0: $box no longer has 'start_x: 0.4}' and 'name: walk_debris_box' to rewrite" >&2; exit 2; }
  family_runs=()
  for x in 0.25 0.30 0.35 0.40 0.45 0.50 0.55 0.60 0.65 0.70; do
    sed -e "/^#/d" -e "s/start_x: 0\.4}/start_x: $x}/" -e "s/^name: walk_debris_box\$/name: debris_box_at_$x/" \
      -e "s/^description: .*/description: \"walk_debris_box's 1 cm box, its near edge at x = $x m\"/" "$box" >"$out/debris_box_at_$x.yaml"
    family_runs+=("$out/debris_box_at_$x.yaml" 1 3)
  done
fi
# The runs as NUL-separated (file, seed) pairs, so that paths may hold spaces.
runs_file=$out/runs.list
: >"$runs_file"
count=0
for ((i = 0; i < ${#family_runs[@]}; i += 3)); do
  file=${family_runs[i]}
  for ((s = ${first:-${family_runs[i + 1]}}; s <= ${last:-${family_runs[i + 2]}}; ++s)); do
    printf '%s\0%s\0' "$file" "$s" >>"$runs_file"
    count=$((count + 1))
  done
done
run_one() {
  local file=$1 seed=$2 name rc=0
  shift 2
  name=$(basename "$file" .yaml)-s$seed
  "$sim" --scenario "$file" --seed "$seed" --no-capture --out "$out/$name" "$@" >"$out/$name.txt" 2>&1 || rc=$?
  if [[ $rc -eq 0 ]] && grep -q "stood: did not fall" "$out/$name.txt"; then
    echo "$name stood"
  elif [[ $rc -eq 2 ]]; then
    echo "$name fell $(grep -o 'FELL at [0-9.]* s' "$out/$name.txt" || echo '(no fall time)')"
  else
    echo "$name error (exit $rc; $out/$name.txt: $(tail -n 1 "$out/$name.txt"))"
  fi
}
export sim out
export -f run_one
# xargs puts each (file, seed) pair after the extra options: run_one takes them back.
# shellcheck disable=SC2016
xargs -0 -r -n 2 -P "${JOBS:-2}" bash -c 'n=$#; run_one "${@:n-1:1}" "${@:n:1}" "${@:1:n-2}"' run_one "$@" \
  <"$runs_file" | sort -V >"$out/results.txt"
cat "$out/results.txt"
awk '{i = match($1, /-s[0-9]+$/); k = substr($1, 1, i - 1); n[k]++; if ($2 == "stood") s[k]++}
     END {for (k in n) printf "%-24s %d of %d stood\n", k, s[k], n[k]}' "$out/results.txt" | sort
echo "$family: $(grep -c ' stood$' "$out/results.txt" || true) of $count runs stood"
if grep -q ' error (' "$out/results.txt"; then
  echo "$0: some runs ended in an error (above)" >&2
  exit 1
fi
