# expect: empty_controllers.yaml:3:14: controllers: must list at least one controller
name: t
controllers: []
