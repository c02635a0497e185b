# expect: huge_grid.yaml:6:42: sweep.grid.payloads.*.mass: the sweep would be 1 runs × 1.04858e\+06 grid points so far; at most 1e\+06
controllers: [{type: pd_gravity}]
simulation: {duration: 30}
metrics: {window: [0, 30]}
payloads: [{attach: 0, detach: 0.5, mass: 0.1}, {attach: 1, detach: 1.5, mass: 0.1}, {attach: 2, detach: 2.5, mass: 0.1}, {attach: 3, detach: 3.5, mass: 0.1}, {attach: 4, detach: 4.5, mass: 0.1}, {attach: 5, detach: 5.5, mass: 0.1}, {attach: 6, detach: 6.5, mass: 0.1}, {attach: 7, detach: 7.5, mass: 0.1}, {attach: 8, detach: 8.5, mass: 0.1}, {attach: 9, detach: 9.5, mass: 0.1}, {attach: 10, detach: 10.5, mass: 0.1}, {attach: 11, detach: 11.5, mass: 0.1}, {attach: 12, detach: 12.5, mass: 0.1}, {attach: 13, detach: 13.5, mass: 0.1}, {attach: 14, detach: 14.5, mass: 0.1}, {attach: 15, detach: 15.5, mass: 0.1}, {attach: 16, detach: 16.5, mass: 0.1}, {attach: 17, detach: 17.5, mass: 0.1}, {attach: 18, detach: 18.5, mass: 0.1}, {attach: 19, detach: 19.5, mass: 0.1}, {attach: 20, detach: 20.5, mass: 0.1}]
sweep: {runs: 1, grid: {payloads.*.mass: [0.1, 0.2]}}
