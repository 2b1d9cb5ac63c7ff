#!/usr/bin/env bash
# The main job: a host simulation of the default robot (wbc-sim): it stands,
# takes a push at the torso, and keeps standing, with every joint board and the
# central firmware in the loop on the virtual CAN buses. Until wbc-sim is
# built, this runs the most complete thing the project has and says so.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/host/bin
robot=boards/default_robot

if [[ -x "$bin/wbc-sim" ]]; then
  out=build/host/demo
  echo "make demo: the default robot stands and takes a 60 N x 0.1 s push at the torso (scenario push),"
  echo "           interim posture-hold controller (the whole-body QP controller is not plugged in yet)"
  "$bin/wbc-sim" --config "$robot/robot.yaml" --scenario push --out "$out"
  echo "plots: $out/com_cop.svg $out/footprint.svg; log: $out/log.csv; CAN captures: $out/can/"
  exit 0
fi

cat <<TXT
make demo: the host simulator (wbc-sim) does not exist yet (a later issue), so this
           is not yet a simulation of the robot. What runs instead:
  1. wbc-codegen: the default robot's joint order, from its URDF and robot.yaml;
  2. wbc-qp: one Maros-Meszaros problem through the in-house QP solver (when ../shared is there);
  3. wbc-central: the central firmware's real-time loop for 2 s against a virtual
     robot (virtual joint boards on the virtual CAN bus), with the PLACEHOLDER
     controller that stands in until the whole-body controller lands.
TXT
echo
"$bin/wbc-codegen" joints --urdf "$robot/default_robot.urdf" --config "$robot/robot.yaml"
echo
mm=../shared/qp/maros_meszaros/CVXQP1_S.QPS
if [[ -f "$mm" ]]; then
  "$bin/wbc-qp" "$mm" | head -c 600
  echo
  echo
fi
# --no-mlock: a demo need not pin memory; the loop says when it misses deadlines.
"$bin/wbc-central" --config "$robot/robot.yaml" --cycles 2000 --no-mlock
