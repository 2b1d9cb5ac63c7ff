# Tuning of the default robot's walking (docs/tuning.md):
#   wbc-tune boards/default_robot/tuning/walk.yaml --out tune-walk
# Learns the momentum and swing tasks' weights and the swing gains by NSGA-II
# over short walks at issue 8's pace (0.3 m strides at 1.0 s per step). The
# held-out walks (another pace, walking sideways) are only run for the
# report. The walk metrics (walk_dcm_rms, steps_missed, cop_tracking_rms)
# come from the walk's own statistics: com_rms / dcm_rms would count the
# distance walked.
controller: ../controller.yaml
robot: ../robot.yaml
parameters:
  - {path: controller.tasks.linear_momentum.weight, min: 0.003, max: 0.3, scale: log}
  - {path: controller.tasks.angular_momentum.weight, min: 0.0001, max: 0.1, scale: log}
  - {path: controller.tasks.l_swing.kp, min: 200, max: 800}
  - {path: controller.tasks.r_swing.kp, min: 200, max: 800}
  - {path: controller.tasks.torso.weight, min: 1, max: 100, scale: log}
scenarios:
  training:
    - {scenario: walk_fast_1s, steps: 3, duration: 5.5}
  held_out:
    - {scenario: walk_fast, steps: 3, duration: 7}
    - {scenario: walk_sideways, steps: 2, duration: 10}
objectives:
  # Walking: a fall dominates, then the DCM against its plan and the
  # touchdowns the swing had to search for.
  - name: walking
    terms: {fall: 1, walk_dcm_rms: 1, steps_missed: 0.1}
  # Contact: the commanded CoP tracked by the measured one (Feng Fig. 4) and
  # the CoP's margin to the sole edges (larger is better).
  - name: contact
    terms: {cop_tracking_rms: 1, cop_margin: -0.5}
optimizer: {population: 8, generations: 3, seed: 1}
