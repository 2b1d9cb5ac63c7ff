# Stand beside small debris with a step and a slope ahead (terrain check: the
# robot itself stays on flat ground at the origin).
name: rough
description: stand on flat ground with debris ahead
duration: 2
seed: 3
terrain: {type: debris, debris_count: 8, debris_size: 0.02}
