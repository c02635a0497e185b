# expect: model_payload_model_free.yaml:3:63: controllers.asmc.model_payload: only model-based controllers have a model to tell \(asmc is model-free\)
name: t
controllers: [{type: pd_gravity}, {type: asmc, model_payload: true}]
