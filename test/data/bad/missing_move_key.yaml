# expect: missing_move_key.yaml:5:7: reference.moves.0.to_deg: missing required key
name: t
reference:
  moves:
    - {at: 10, duration: 10}
controllers: [{type: proposed}]
