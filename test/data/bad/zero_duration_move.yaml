# expect: zero_duration_move.yaml:6:26: reference.moves.0.duration: must be > 0, got 0
name: t
reference:
  start_deg: [90, -180]
  moves:
    - {at: 10, duration: 0, to_deg: [45, -135]}
controllers: [{type: proposed}]
