# expect: digits_name.yaml:2:40: controllers.0.name: a controller name is a file name and a --set key
controllers: [{type: pd_gravity, name: '007'}]
