# expect: window_outside_run.yaml:4:19: metrics.window: must be \[t0, t1\] with 0 <= t0 < t1 <= simulation.duration \(150 s\), got \[20, 200\]
name: t
simulation: {duration: 150}
metrics: {window: [20, 200]}
controllers: [{type: proposed}]
