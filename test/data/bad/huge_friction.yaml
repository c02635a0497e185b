# expect: huge_friction.yaml:3:28: plant.viscous_friction.0: must be within \[0, 10000\] N·m·s/rad
controllers: [{type: pd_gravity}]
plant: {viscous_friction: [2.0e9, 0.1]}
