# expect: empty_grid.yaml:4:41: sweep.grid.simulation.control_rate: must list at least one value
simulation: {control_rate: 1000}
controllers: [{type: pd_gravity}]
sweep: {grid: {simulation.control_rate: []}}
