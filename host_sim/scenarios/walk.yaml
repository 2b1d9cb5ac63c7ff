# PLACEHOLDER: walking needs the whole-body controller (control/wbc/) and a
# footstep planner in the seam; the interim posture-hold controller cannot
# step. The footstep plan is read, and the run stands in place.
name: walk
description: "walk a footstep plan (placeholder: the walking controller is not yet connected to the whole-body QP)"
placeholder: "the step behaviour (control/behaviour) is not yet connected to the whole-body QP in the central pipeline; the robot stands while the plan is ignored"
duration: 4
seed: 1
terrain: {type: flat}
walk: {step_length: 0.2, step_duration: 0.8, steps: 6}
