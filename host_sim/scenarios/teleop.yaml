# PLACEHOLDER: teleoperation replay belongs to a later issue; the robot stands.
name: teleop
description: "replay a teleoperation recording (placeholder, a later issue)"
placeholder: "teleoperation replay is a later issue; the robot stands"
duration: 2
seed: 1
terrain: {type: flat}
