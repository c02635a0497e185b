# expect: bad_variant.yaml:3:18: plant.variant: unknown variant .printed.; valid variants: consistent, as_printed
name: t
plant: {variant: printed}
controllers: [{type: proposed}]
