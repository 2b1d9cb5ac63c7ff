#!/usr/bin/env bash
# The main job: a host simulation of the default robot. Until the simulator
# (wbc-sim) exists, this runs the most complete thing the project has and
# says plainly what that is.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/host/bin
robot=boards/default_robot

if [[ -x "$bin/wbc-sim" ]]; then
  exec "$bin/wbc-sim" --config "$robot/robot.yaml"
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
