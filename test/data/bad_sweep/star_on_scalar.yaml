# expect: star_on_scalar.yaml:5:28: sweep.draws.plant.gravity.\*: 'plant.gravity' is not a list
plant: {gravity: 9.81}
controllers: [{type: pd_gravity}]
sweep:
  draws: {plant.gravity.*: {uniform: [9, 10]}}
