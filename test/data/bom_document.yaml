# a byte-order mark, then a comment and an explicit start
---
name: t
controllers: [{type: pd_gravity}]
simulation: {duration: 1}
metrics: {window: [0, 1]}
