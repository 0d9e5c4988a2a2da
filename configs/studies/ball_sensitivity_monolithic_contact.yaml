# Mechanism check for configs/studies/ball_sensitivity_monolithic.yaml (not a calibration):
# lut's box ball, which the monolithic controllers were evolved with, moves along the contact
# normal when pushed (a frictionless contact) and stops when the push stops (no rolling). Does
# giving bullet's ball those two properties, one at a time and together, bring back the goals
# from the starts behind the ball? Ball-robot friction 0 (the box's contact), 0.1 (the sweep's
# lowest) and 0.3 (bullet's default), crossed with rolling resistance 0.02 (default) and 0.2
# (the sweep's highest: a ball at 80 mm/s stops within 3 mm). The same five shipped controllers,
# trial seeds and live sensors as the sweep.
# evoball study configs/studies/ball_sensitivity_monolithic_contact.yaml --out runs/studies/ball_sensitivity_monolithic_contact --threads 2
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
  - {key: bullet.ball_robot_friction, values: [0, 0.1, 0.3], conditions: [bullet]}
  - {key: bullet.ball_rolling_resistance, values: [0.02, 0.2], conditions: [bullet]}
design: crossed
trials: {repeats: 5, seed: 2086}
metrics: [fitness, success, scored, steps_to_score, ball_path_m]
bootstrap: 2000
