# expect: payloads_overflow.yaml:4:41: payloads.0.mass: must be within \[0, 10000\] kg \(a payload: up to ten tonnes\), got 1e\+308
# Each payload is bounded, so overlapping ones cannot add up to infinity mid-run.
controllers: [{type: pd_gravity}]
payloads: [{attach: 0, detach: 2, mass: 1.0e308}, {attach: 1, detach: 3, mass: 1.0e308}]
