# expect: second_flow_document.yaml:3:1: a second YAML document
--- {name: t, controllers: [{type: pd_gravity}]}
--- {name: u}
