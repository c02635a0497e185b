# docs/own-arm.md's scenario: a plant and what to compare, little else.
# The Panda starts at its file's "home" keyframe (elbench's default pose for
# an MJCF arm that names one), makes one 40° move of its base joint and comes
# back, with the file's force ranges as torque limits.
name: panda_first_look
plant: {model: mjcf, file: ../../models/panda/panda.xml, tip: hand, torque_limit: effort}
reference:
  moves:
    - {at: 1, duration: 2, to_deg: [40, 0, 0, -90, 0, 90, -45]}
    - {at: 4, duration: 2, to_deg: [0, 0, 0, -90, 0, 90, -45]}
bounds: {rho0_deg: 10, rho_ss_deg: 1, omega: 0.5}
simulation: {duration: 7}
controllers:
  - {type: computed_torque}
  - {type: pd_gravity}
  - {type: proposed}
  - {type: ablf}
