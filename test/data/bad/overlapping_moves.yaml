# expect: overlapping_moves.yaml:7:12: reference.moves.1.at: overlaps the previous move, which ends at 20 s
name: t
reference:
  start_deg: [90, -180]
  moves:
    - {at: 10, duration: 10, to_deg: [45, -135]}
    - {at: 15, duration: 8, to_deg: [90, -90]}
controllers: [{type: proposed}]
