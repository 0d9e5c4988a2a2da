# A dimmer room (light 0.6): blur (static-trained sensors, reference) against still frames and
# against the spinning-trained goal detector, hierarchical push to goal.
# Regenerates docs/results/blur-dim-light/study-hierarchical/ (tools/check_results configs/studies/results/blur_dim_light_hierarchical.yaml checks it):
# evoball study configs/studies/results/blur_dim_light_hierarchical.yaml --out runs/results/blur_dim_light_hierarchical --threads 2
config: configs/push_to_goal_hierarchical.yaml
controllers:
  - docs/results/blur-ablation/controllers/ptg-hier-s?.sexpr
conditions:
  blur:
    backend: bullet
    set: {sensors.source: live, sensors.ball_detector: docs/results/sensors/ball_detector.yaml,
      sensors.goal_detector: docs/results/sensors/goal_detector.yaml,
      sensors.ball_position: docs/results/sensors/ball_position.yaml, sensors.light_level: 0.6, children: "[configs/primitives/pushing_s4.txt, configs/primitives/spiralling_s3.txt]"}
  still:
    backend: bullet
    set: {sensors.source: live, sensors.ball_detector: docs/results/sensors/ball_detector.yaml,
      sensors.goal_detector: docs/results/sensors/goal_detector.yaml,
      sensors.ball_position: docs/results/sensors/ball_position.yaml, sensors.light_level: 0.6, camera.blur.enabled: false, children: "[configs/primitives/pushing_s4.txt, configs/primitives/spiralling_s3.txt]"}
  spinning:
    backend: bullet
    set: {sensors.source: live, sensors.ball_detector: docs/results/sensors/ball_detector.yaml,
      sensors.goal_detector: docs/results/blur-trained-sensors/sensors/goal_detector_spinning.yaml,
      sensors.ball_position: docs/results/sensors/ball_position.yaml, sensors.light_level: 0.6, children: "[configs/primitives/pushing_s4.txt, configs/primitives/spiralling_s3.txt]"}
trials: {repeats: 10, seed: 7}
metrics: [fitness, success, scored]
bootstrap: 2000
