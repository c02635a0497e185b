# expect: huge_number.yaml:3:18: plant.gravity: must be a finite number, got .1e400.
name: t
plant: {gravity: 1e400}
controllers: [{type: proposed}]
