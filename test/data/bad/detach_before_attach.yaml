# expect: detach_before_attach.yaml:4:26: payloads.0.detach: must be after attach \(30 s\), got 20
name: t
payloads:
  - {attach: 30, detach: 20, mass: 0.5}
controllers: [{type: proposed}]
