# expect: duplicate_controller_name.yaml:5:5: controllers.proposed: duplicate controller name .proposed.
name: t
controllers:
  - {type: proposed}
  - {type: proposed, eta: 0.5}
