# expect: unknown_gain.yaml:4:18: controllers.asmc.Lambda: unknown key; valid keys: K, K0,
name: t
controllers:
  - {type: asmc, Lambda: [4, 4]}
