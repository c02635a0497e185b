# expect: disturbance_under_plant.yaml:3:22: plant.disturbance: the disturbance is an input of the run now, not of the plant: move it to a top-level 'disturbance:' section
name: t
plant: {disturbance: {amplitude: [2, 2], angular_frequency: 0.1}}
controllers: [{type: pd_gravity}]
