# expect: unknown_model.yaml:3:16: plant.model: unknown model 'puma'; valid models: two_link, three_link
name: t
plant: {model: puma}
controllers: [{type: pd_gravity}]
