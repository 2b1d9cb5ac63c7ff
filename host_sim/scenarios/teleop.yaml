# Teleoperation (docs/teleoperation.md): the whole-body pipeline follows a
# recorded human motion stream, retargeted, ZMP-corrected, through the
# authenticated channel. Needs --motion FILE (a recording, e.g. from
# wbc-teleop-motion: the slides' wave, squats, arms up, four steps) or
# --teleop-listen PORT (a live stream from wbc-teleop-send).
#   wbc-teleop-motion -o slides.motion
#   wbc-sim --scenario teleop --motion slides.motion --out out/teleop
# The stream starts after 1 s (--teleop-start); the four steps are walked
# once the operator has stood still for 1 s, at the walker's pace (3.5 s/step).
name: teleop
description: "replay a teleoperation recording (--motion FILE) or a live stream (--teleop-listen PORT)"
duration: 45
seed: 1
terrain: {type: flat}
