# expect: missing_path.yaml:5:25: sweep.draws.plant.gravty: path does not exist in the scenario \(no 'plant.gravty'\)
plant: {gravity: 9.81}
controllers: [{type: pd_gravity}]
sweep:
  draws: {plant.gravty: {uniform: [9, 10]}}
