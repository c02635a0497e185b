# expect: unknown_plant_key.yaml:3:9: plant.masss: unknown key; valid keys: model,
name: t
plant: {masss: [1, 1]}
controllers: [{type: proposed}]
