# expect: bad_gain.yaml:4:27: controllers.proposed.eta: must be > 0, got -1
name: t
controllers:
  - {type: proposed, eta: -1}
