# expect: syntax_error.yaml:3:20: YAML syntax error
name: t
plant: {mass: [1, 1}
controllers: [{type: proposed}]
