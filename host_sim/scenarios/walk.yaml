# Walk a footstep plan with the whole-body pipeline's walk mode
# (firmware/central/whole_body: WalkingController -> DCM/momentum, swing-foot
# pose task, contact ramps, estimator contacts, heel strike from the sole
# force). THOR's gait (Hopkins et al. 2015, V): 10 steps of 0.175 m, 3.5 s
# per step (0.7 s double support + 2.8 s swing), 0.09 m swing apex.
# CLI: --walk straight|sideways|turn|plan, --footsteps PLAN.yaml, --steps,
# --step-length, --step-duration, --apex, --turn-angle, --walk-start.
name: walk
description: "walk 10 steps of 0.175 m at 3.5 s per step (THOR's gait)"
duration: 42
seed: 1
terrain: {type: flat}
walk:
  type: straight          # straight | sideways | turn | plan
  steps: 10
  step_length: 0.175      # m (negative: backwards); sideways: the side step
  step_duration: 3.5      # s, double support + swing
  transfer_fraction: 0.2  # share of the step in double support
  apex: 0.09              # m above the higher end of the swing
  start: 1.0              # s standing before the first step
