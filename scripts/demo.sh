#!/usr/bin/env bash
# The main job: a host simulation of the default robot (wbc-sim): it stands,
# takes a push at the torso, and keeps standing, with every joint board and the
# central firmware in the loop on the virtual CAN buses.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/host/bin
robot=boards/default_robot

if [[ ! -x "$bin/wbc-sim" ]]; then
  echo "make demo: $bin/wbc-sim is not built (run: make host)" >&2
  exit 1
fi
out=build/host/demo
echo "make demo: the default robot stands and takes a 150 N x 0.1 s shove at the torso (scenario push),"
echo "           balanced by the whole-body QP controller (time-varying DCM, Hopkins et al. 2015)"
echo "           with every joint board and the central firmware in the loop on the virtual CAN buses"
"$bin/wbc-sim" --config "$robot/robot.yaml" --scenario push --push-force 150 --out "$out"
echo "plots: $out/com_cop.svg $out/footprint.svg; log: $out/log.csv; CAN captures: $out/can/"
