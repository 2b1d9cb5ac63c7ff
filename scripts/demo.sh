#!/usr/bin/env bash
# The main job: a host simulation of the default robot. Until the simulator
# (wbc-sim) exists, this runs the most complete thing the project has and
# says plainly what that is.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/host/bin

if [[ -x "$bin/wbc-sim" ]]; then
  exec "$bin/wbc-sim" --robot boards/default_robot/robot.yaml
fi

echo "make demo: the host simulator (wbc-sim) is not built yet; it is the subject of a later issue."
echo "make demo: running what exists instead: the foundation self-checks on host and Cortex-M4."
echo
build/host/tests/control_math_so3_test --gtest_brief=1
if [[ -x build/cortex-m4/tests/control_math_so3_selftest.elf ]] || { cmake --preset cortex-m4 >/dev/null && cmake --build --preset cortex-m4 >/dev/null; }; then
  scripts/qemu-m4.sh build/cortex-m4/tests/control_math_so3_selftest.elf
fi
