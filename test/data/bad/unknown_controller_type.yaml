# expect: unknown_controller_type.yaml:3:22: controllers.lqr.type: unknown controller type .lqr.; valid types: proposed, ablf, asmc, pd_gravity, computed_torque
name: t
controllers: [{type: lqr}]
