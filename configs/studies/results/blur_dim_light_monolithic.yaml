# A dimmer room (light 0.6): blur (reference) against still frames, monolithic push to goal.
# Regenerates docs/results/blur-dim-light/study-monolithic/ (tools/check_results configs/studies/results/blur_dim_light_monolithic.yaml checks it):
# evoball study configs/studies/results/blur_dim_light_monolithic.yaml --out runs/results/blur_dim_light_monolithic --threads 2
config: configs/push_to_goal_monolithic.yaml
controllers:
  - docs/results/blur-ablation/controllers/ptg-mono-s?.sexpr
conditions:
  blur:
    backend: bullet
    set: {sensors.source: live, sensors.ball_detector: docs/results/sensors/ball_detector.yaml,
      sensors.goal_detector: docs/results/sensors/goal_detector.yaml,
      sensors.ball_position: docs/results/sensors/ball_position.yaml, sensors.light_level: 0.6}
  still:
    backend: bullet
    set: {sensors.source: live, sensors.ball_detector: docs/results/sensors/ball_detector.yaml,
      sensors.goal_detector: docs/results/sensors/goal_detector.yaml,
      sensors.ball_position: docs/results/sensors/ball_position.yaml, sensors.light_level: 0.6, camera.blur.enabled: false}
trials: {repeats: 10, seed: 7}
metrics: [fitness, success, scored]
bootstrap: 2000
