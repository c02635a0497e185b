# expect: unknown_top_key.yaml:3:1: controler: unknown key; valid keys: name, plant,
name: t
controler: [{type: proposed}]
controllers: [{type: proposed}]
