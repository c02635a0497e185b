# expect: wrong_type.yaml:4:12: plant.gravity: must be a finite number, got .heavy.
name: t
plant:
  gravity: heavy
controllers: [{type: proposed}]
