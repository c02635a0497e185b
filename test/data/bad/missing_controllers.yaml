# expect: missing_controllers.yaml:2:1: controllers: missing required key
name: t
plant: {variant: consistent}
