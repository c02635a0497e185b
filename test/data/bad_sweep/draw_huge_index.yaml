# expect: draw_huge_index.yaml:4:52: sweep.draws.controllers.123456789012345678901234.Kp: path does not exist in the scenario \(no 'controllers.123456789012345678901234'\)
controllers: [{type: pd_gravity}]
sweep:
  draws: {controllers.123456789012345678901234.Kp: {uniform: [50, 100]}}
