# expect: tiny_link_mass.yaml:4:21: plant.mass.1: must be within \[0.001, 10000\] kg \(a link's mass: a gram to ten tonnes\), got 1e-09
# A nanogram link passes every sign rule and made a 0.5 s run take minutes (issue 13).
controllers: [{type: pd_gravity}]
plant: {mass: [2.0, 1.0e-9]}
