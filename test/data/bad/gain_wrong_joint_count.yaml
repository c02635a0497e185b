# expect: gain_wrong_joint_count.yaml:4:37: controllers.proposed.Phi: must be a list of 3 numbers or one number, got 2
name: t
plant: {model: three_link}
controllers: [{type: proposed, Phi: [1, 1]}]
