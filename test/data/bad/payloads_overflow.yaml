# expect: payloads_overflow.yaml:3:80: payloads.1.mass: the payloads present at 1 s add up to more than a number can hold
controllers: [{type: pd_gravity}]
payloads: [{attach: 0, detach: 2, mass: 1.0e308}, {attach: 1, detach: 3, mass: 1.0e308}]
