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
#           loose debris, a step at 1.0 s/step) on seeds 1-6: 54 runs
# FIRST_SEED LAST_SEED replace the family's seeds (fresh seeds: 7 9).
# JOBS (environment, default 2) runs that many at once; OUT (default a
# temporary directory, removed) keeps each run's output as OUT/<scenario>-s<seed>.
# e.g. host_sim/terrain_sweep.sh build/host/bin/wbc-sim unseen -- --controller-config /tmp/c.yaml
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
sim=$1 family=$2
shift 2
first="" last=""
if [[ $# -ge 2 && $1 != -- ]]; then first=$1 last=$2; shift 2; fi
[[ ${1:-} == -- ]] && shift
scen=$here/scenarios terr=$here/scenarios/terrain
case $family in
  steps) runs=("$scen/walk_step_up.yaml 1 10" "$terr/step_1cm_at_0.30.yaml 1 6" "$terr/step_1cm_at_0.35.yaml 1 6"
               "$terr/step_1cm_at_0.45.yaml 1 6" "$terr/step_1cm_at_0.50.yaml 1 6" "$terr/step_1.5cm_at_0.40.yaml 1 6"
               "$scen/walk_step_up_2cm.yaml 1 6") ;;
  unseen) runs=("$terr/fast_step_up.yaml 1 6" "$terr/stairs_up_2x1cm.yaml 1 6" "$terr/step_down_1cm.yaml 1 6"
                "$terr/step_1cm_at_0.25.yaml 1 6" "$terr/step_1cm_at_0.60.yaml 1 6" "$terr/walk_debris.yaml 1 6"
                "$terr/box_1cm_0.30_long.yaml 1 6" "$scen/walk_debris_box.yaml 1 6" "$terr/box_1cm_0.50_long.yaml 1 6") ;;
  *) echo "family: steps or unseen" >&2; exit 2 ;;
esac
out=${OUT:-}
if [[ -z $out ]]; then out=$(mktemp -d); trap 'rm -rf "$out"' EXIT; fi
mkdir -p "$out"
jobs=()
for r in "${runs[@]}"; do
  read -r file lo hi <<<"$r"
  for ((s = ${first:-$lo}; s <= ${last:-$hi}; ++s)); do jobs+=("$file $s"); done
done
# The extra options travel as one string: options with spaces in them are not supported.
sim_args="$*"
export sim out sim_args
run_one() {
  local file=$1 seed=$2 name
  name=$(basename "$file" .yaml)-s$seed
  # shellcheck disable=SC2086
  if "$sim" --scenario "$file" --seed "$seed" --no-capture --out "$out/$name" $sim_args >"$out/$name.txt" 2>&1 &&
     grep -q "stood: did not fall" "$out/$name.txt"; then
    echo "$name stood"
  else
    echo "$name fell $(grep -o 'FELL at [0-9.]* s' "$out/$name.txt" || echo '(no result)')"
  fi
}
export -f run_one
printf '%s\n' "${jobs[@]}" | xargs -P "${JOBS:-2}" -L1 bash -c 'run_one "$0" "$1"' | sort | tee "$out/results.txt"
awk '{split($1, a, "-s"); n[a[1]]++; if ($2 == "stood") s[a[1]]++}
     END {for (k in n) printf "%-24s %d of %d stood\n", k, s[k], n[k]}' "$out/results.txt" | sort
echo "$family: $(grep -c ' stood$' "$out/results.txt" || true) of ${#jobs[@]} runs stood"
