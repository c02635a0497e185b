# expect: coulomb_width_zero.yaml:3:54: plant.coulomb_width: must be within \[0.0001, 10\] rad/s \(the smoothing width: narrower is stiffer\), got 0
controllers: [{type: pd_gravity}]
plant: {coulomb_friction: [1.0, 0.5], coulomb_width: 0}
