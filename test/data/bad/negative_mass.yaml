# expect: negative_mass.yaml:4:15: plant.mass.1: must be > 0, got -1
name: t
plant:
  mass: [1.0, -1]
controllers: [{type: proposed}]
