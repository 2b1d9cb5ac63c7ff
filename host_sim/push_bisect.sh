#!/bin/bash
# Largest push survived, by bisection on the force of a 0.1 s shove at the
# back of the torso (+x), with wbc-sim and the whole-body pipeline.
#   host_sim/push_bisect.sh WBC_SIM SCENARIO PUSH_TIME DURATION LOW HIGH [STEPS]
# e.g. double support:  host_sim/push_bisect.sh build/host/bin/wbc-sim push 2.0 7 150 300
#      single support:  host_sim/push_bisect.sh build/host/bin/wbc-sim stand_single 4.5 9.5 100 300
# Give DURATION at least 5 s after the push: a fall near the limit takes over 2 s to tip past 45 deg.
# LOW must be survived and HIGH must be a fall; prints every trial and the bracket.
set -euo pipefail
sim=$1 scenario=$2 t=$3 duration=$4 lo=$5 hi=$6 steps=${7:-8}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
survives() {
  "$sim" --scenario "$scenario" --push-force "$1" --push-direction 1,0,0 --push-body torso --push-time "$t" \
    --push-duration 0.1 --duration "$duration" --no-capture --out "$out" 2>&1 | grep -q "stood: did not fall"
}
survives "$lo" || { echo "the low bound $lo N is not survived"; exit 1; }
! survives "$hi" || { echo "the high bound $hi N is survived"; exit 1; }
for ((i = 0; i < steps; ++i)); do
  mid=$(python3 -c "print(round(($lo + $hi) / 2, 1))")
  if survives "$mid"; then lo=$mid; echo "$mid N: stood"; else hi=$mid; echo "$mid N: fell"; fi
done
echo "largest survived: $lo N (${lo} N x 0.1 s = $(python3 -c "print(round($lo * 0.1, 2))") N s); smallest fall: $hi N"
