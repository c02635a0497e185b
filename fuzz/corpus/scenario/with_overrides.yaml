name: t
controllers: [{type: proposed}, {type: pd_gravity}]
#--set
controllers.proposed.eta=0.5
plant.mass=[2,2]
