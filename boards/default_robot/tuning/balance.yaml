# Tuning of the default robot's whole-body controller (docs/tuning.md):
#   wbc-tune boards/default_robot/tuning/balance.yaml --out tune-balance
# Learns the CoM, torso and posture tasks' weights and PD gains, and whether
# the two CoP tasks are on, by NSGA-II over rollouts of the training motions
# (squat, weight shift, a 120 N shove); the held-out motions and shoves
# (reach, a 180 N shove, rough ground, a balance board, two walking steps) are
# only run for the report, as in Penco et al. (Ivaldi 2019 slides): tune on
# one set, check the chosen controller on motions it never saw.
#
# Paths address controller.yaml: lists of named entries (tasks, contacts) by
# name. Ranges are in the file's units; scale: log searches log10(value).
# levels: [off, 0, ...] maps the decision to "enabled: false" or the task's
# priority level (levels > 0 matter with priorities: strict).
controller: ../controller.yaml
robot: ../robot.yaml
parameters:
  - {path: controller.tasks.com.weight, min: 10, max: 1000, scale: log}
  - {path: controller.tasks.com.kp, min: 10, max: 150}
  - {path: controller.tasks.com.kd, min: 4, max: 30}
  - {path: controller.tasks.torso.weight, min: 1, max: 100, scale: log}
  - {path: controller.tasks.torso.kp, min: 10, max: 150}
  - {path: controller.tasks.torso.kd, min: 4, max: 30}
  - {path: controller.tasks.posture.weight, min: 0.01, max: 1, scale: log}
  - {path: controller.tasks.posture.kp, min: 5, max: 80}
  - {path: controller.tasks.posture.kd, min: 2, max: 20}
  - {path: controller.tasks.l_cop.level, levels: [off, 0]}
  - {path: controller.tasks.r_cop.level, levels: [off, 0]}
scenarios:
  training:
    - {scenario: squat, duration: 4}
    - {scenario: weight_shift, duration: 4}
    - {scenario: push, duration: 3.5, push_force: 120}
  held_out:
    - {scenario: reach, duration: 4}
    - {scenario: push, duration: 3.5, push_force: 180}
    - {scenario: rough, duration: 3}
    - {scenario: balance_board, duration: 4}
    # Walking at another stride and pace than walk.yaml's (0.175 m, 3.5 s).
    - {scenario: walk, steps: 2, step_length: 0.12, step_duration: 3.0, duration: 8}
objectives:
  # Tracking: the joints against the scenario's posture references (rad RMS)
  # plus the CoM's drift from where it stood (m RMS).
  - name: tracking
    terms: {joint_rms: 1, com_rms: 1}
  # Balance: a fall dominates (1 + the share of the run lost), then the DCM's
  # excursion and the CoP's margin to the foot edges (larger is better).
  - name: balance
    terms: {fall: 1, dcm_rms: 1, cop_margin: -0.5}
optimizer: {population: 16, generations: 6, seed: 1}
