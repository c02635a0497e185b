# expect: invalid_utf8.yaml:2:10: not valid UTF-8 text
name: café
controllers: [{type: pd_gravity}]
