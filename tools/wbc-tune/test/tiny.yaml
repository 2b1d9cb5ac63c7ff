# The ctest case of wbc-tune (tools/wbc-tune/test/CMakeLists.txt): three
# parameters, one 1 s training scenario (a 40 N shove at 0.4 s), population
# 8. Small on purpose: it checks determinism, MPI == one process and resume,
# not tuning quality (docs/tuning.md has the real runs).
controller: ../../../boards/default_robot/controller.yaml
parameters:
  - {path: controller.tasks.com.kp, min: 20, max: 120}
  - {path: controller.tasks.torso.weight, min: 1, max: 100, scale: log}
  - {path: controller.tasks.torso.level, levels: [off, 0]}
scenarios:
  training:
    - {scenario: push, duration: 1, push_time: 0.4, push_force: 40}
  held_out:
    - {scenario: stand, duration: 0.5}
objectives:
  - name: tracking
    terms: {joint_rms: 1, com_rms: 1}
  - name: balance
    terms: {fall: 1, dcm_rms: 1}
optimizer: {population: 8, generations: 2, seed: 7}
