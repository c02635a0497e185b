# expect: second_document.yaml:4:1: a second YAML document
name: t
controllers: [{type: pd_gravity}]
---
name: u
