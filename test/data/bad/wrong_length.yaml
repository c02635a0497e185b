# expect: wrong_length.yaml:4:9: plant.mass: must be a list of 2 numbers, got 3
name: t
plant:
  mass: [1.0, 1.0, 1.0]
controllers: [{type: proposed}]
