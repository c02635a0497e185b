# expect: mapping_as_key.yaml:4:5: payloads.0: a key must be a name, got a mapping
name: t
payloads:
  - {attach: 30, detach: 20, mas05s}: .
controllers: [{type: proposed}]
