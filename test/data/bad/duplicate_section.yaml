# expect: duplicate_section.yaml:5:1: metrics: duplicate key \(first at line 3\)
name: t
metrics: {window: [0, 1]}
simulation: {duration: 1}
metrics: {window: [0, 0.5]}
controllers: [{type: pd_gravity}]
