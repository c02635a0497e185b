# expect: non_finite.yaml:3:17: plant.radius: must be a finite number, got .\.nan.
name: t
plant: {radius: .nan}
controllers: [{type: proposed}]
