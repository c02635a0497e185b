# expect: multiline_grid_value.yaml:3:23: sweep.grid.name.0: a grid or choice value must be one line
controllers: [{type: pd_gravity}]
sweep: {grid: {name: ["a\nb", c]}}
