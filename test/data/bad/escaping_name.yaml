# expect: escaping_name.yaml:3:40: controllers.0.name: a controller name is a file name and a --set key
name: t
controllers: [{type: pd_gravity, name: ../../escaped}]
