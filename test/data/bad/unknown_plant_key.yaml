# expect: unknown_plant_key.yaml:3:9: plant.masss: unknown key; valid keys: com, coulomb_friction, coulomb_width, gravity, length, mass, model, radius, torque_limit, variant, viscous_friction
name: t
plant: {masss: [1, 1]}
controllers: [{type: proposed}]
