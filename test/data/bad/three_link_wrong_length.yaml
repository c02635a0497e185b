# expect: three_link_wrong_length.yaml:3:34: plant.mass: must be a list of 3 numbers, got 2
name: t
plant: {model: three_link, mass: [1, 1]}
controllers: [{type: pd_gravity}]
