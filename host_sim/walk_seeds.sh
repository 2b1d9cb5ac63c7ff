#!/bin/sh
# Runs one scenario over several noise seeds and counts the falls: a single
# seed says little about a marginal gait (walk_fast at 1.5 s/step walks with
# seed 1 and falls with seed 2). Host-only tool, docs/balance-walking.md.
# usage: host_sim/walk_seeds.sh WBC_SIM SCENARIO FIRST_SEED LAST_SEED [extra wbc-sim options]
set -eu
if [ $# -lt 4 ]; then
  echo "usage: $0 WBC_SIM SCENARIO FIRST_SEED LAST_SEED [options]" >&2
  exit 2
fi
sim=$1; scenario=$2; first=$3; last=$4; shift 4
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
stood=0; runs=0
seed=$first
while [ "$seed" -le "$last" ]; do
  log=$("$sim" --scenario "$scenario" --seed "$seed" --no-capture --out "$out/run" "$@" 2>&1) || true
  dcm=$(printf '%s\n' "$log" | sed -n 's/.*walk_dcm_error_max_m: //p')
  if printf '%s\n' "$log" | grep -q "stood: did not fall"; then
    result=stood; stood=$((stood + 1))
  else
    result=$(printf '%s\n' "$log" | grep -o "FELL at [0-9.]* s" || echo "no result")
  fi
  echo "seed $seed: $result, DCM error max ${dcm:-?} m"
  runs=$((runs + 1)); seed=$((seed + 1))
done
echo "$scenario: $stood of $runs seeds stood"
