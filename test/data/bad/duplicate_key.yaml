# expect: duplicate_key.yaml:3:23: plant.radius: duplicate key \(first at line 3\)
name: t
plant: {radius: 0.05, radius: -1}
controllers: [{type: pd_gravity}]
