# expect: com_outside_link.yaml:4:9: plant.com.0: must be within the link
name: t
plant:
  com: [1.5, 0.5]
controllers: [{type: proposed}]
