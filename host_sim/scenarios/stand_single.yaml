# Single-support stance (StandBehaviour, Hopkins IV-A): from 1 s the DCM
# moves onto the left sole (1.5 s), the right foot unloads (0.2 s ramp) and
# lifts 5 cm (1 s); the robot then balances on the left foot.
name: stand_single
description: "stand on the left foot"
duration: 10
seed: 1
terrain: {type: flat}
stance:
  - {time: 1.0, support: left}
