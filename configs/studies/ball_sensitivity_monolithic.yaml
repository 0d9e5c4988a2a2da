# Ball sensitivity of the monolithic transfer: the five shipped monolithic push-to-goal best-of-runs
# (docs/results/transfer-ptg-monolithic-live/controllers/, evolved in lut with the ball as a box),
# in lut (the reference) and in bullet with one ball parameter at a time swept over a range
# (design one_at_a_time: the others at bullet's defaults, docs/bullet.md). Each factor's values
# include bullet's default. Where the ranges come from:
#   ball_rolling_resistance: the default 0.02 is an order-of-magnitude assumption (docs/bullet.md,
#     "Calibration"; no measurement for a felt ball on a smooth board was found): a decade either
#     side in half-decade steps. 0.2 stops a ball pushed at the robot's top speed within 3 mm
#     (near lut's box), 0.002 lets it roll on for about 27 cm;
#   ball_floor_friction, ball_robot_friction: estimates (0.5, 0.3; no measurement was available
#     here): a bracket from 0.1 to 1.0 around them;
#   ball_wall_restitution: the ITF rule gives e = 0.73-0.76 for a drop from 254 cm (docs/bullet.md);
#     R. Cross (Sports Engineering 1999) measures e as a function of impact speed, so a range
#     from 0.25 to 0.9 around it;
#   ball_robot_restitution: an estimate (0.6) of the ball on the Khepera's shell: 0.2 to 0.8;
#   world.ball.mass_kg: the ITF limits 56.0-59.4 g, and half and double the default 57 g.
# evoball study configs/studies/ball_sensitivity_monolithic.yaml --out runs/studies/ball_sensitivity_monolithic --threads 2
config: configs/push_to_goal_monolithic.yaml
controllers:
  - docs/results/transfer-ptg-monolithic-live/controllers/ptg-mono-s*.sexpr
conditions:
  lut: {backend: lut}
  bullet:
    backend: bullet
    set: {sensors.source: live, sensors.ball_detector: docs/results/sensors/ball_detector.yaml,
      sensors.goal_detector: docs/results/sensors/goal_detector.yaml,
      sensors.ball_position: docs/results/sensors/ball_position.yaml}
factors:
  - {key: bullet.ball_rolling_resistance, values: [0.002, 0.0063, 0.02, 0.063, 0.2],
     conditions: [bullet]}
  - {key: bullet.ball_floor_friction, values: [0.1, 0.25, 0.5, 1.0], conditions: [bullet]}
  - {key: bullet.ball_robot_friction, values: [0.1, 0.3, 0.6, 1.0], conditions: [bullet]}
  - {key: bullet.ball_wall_restitution, values: [0.25, 0.5, 0.75, 0.9], conditions: [bullet]}
  - {key: bullet.ball_robot_restitution, values: [0.2, 0.4, 0.6, 0.8], conditions: [bullet]}
  - {key: world.ball.mass_kg, values: [0.0285, 0.056, 0.057, 0.0594, 0.114], conditions: [bullet]}
design: one_at_a_time
trials: {repeats: 5, seed: 2086}
metrics: [fitness, success, scored, steps_to_score, ball_path_m]
bootstrap: 2000
