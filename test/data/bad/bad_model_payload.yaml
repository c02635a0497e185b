# expect: bad_model_payload.yaml:3:54: controllers.computed_torque.model_payload: must be none, true or a mass in kg, got 'heavy'
name: t
controllers: [{type: computed_torque, model_payload: heavy}]
