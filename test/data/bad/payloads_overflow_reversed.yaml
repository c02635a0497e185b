# expect: payloads_overflow_reversed.yaml:2:41: payloads.0.mass: the payloads present at 1 s add up
payloads: [{attach: 1, detach: 3, mass: 1.0e308}, {attach: 0, detach: 2, mass: 1.0e308}]
controllers: [{type: pd_gravity}]
