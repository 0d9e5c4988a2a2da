# A goal detector trained on spinning, blurred images (hierarchical push to goal): bullet with it
# (reference) against bullet with the static-trained detector and against lut.
# Regenerates docs/results/blur-trained-sensors/study-hierarchical/ (tools/check_results configs/studies/results/blur_trained_sensors_hierarchical.yaml checks it):
# evoball study configs/studies/results/blur_trained_sensors_hierarchical.yaml --out runs/results/blur_trained_sensors_hierarchical --threads 2
config: configs/push_to_goal_hierarchical.yaml
controllers:
  - docs/results/blur-ablation/controllers/ptg-hier-s?.sexpr
conditions:
  spinning:
    backend: bullet
    set: {sensors.source: live, sensors.ball_detector: docs/results/sensors/ball_detector.yaml,
      sensors.goal_detector: docs/results/blur-trained-sensors/sensors/goal_detector_spinning.yaml,
      sensors.ball_position: docs/results/sensors/ball_position.yaml, children: "[configs/primitives/pushing_s4.txt, configs/primitives/spiralling_s3.txt]"}
  static:
    backend: bullet
    set: {sensors.source: live, sensors.ball_detector: docs/results/sensors/ball_detector.yaml,
      sensors.goal_detector: docs/results/sensors/goal_detector.yaml,
      sensors.ball_position: docs/results/sensors/ball_position.yaml, children: "[configs/primitives/pushing_s4.txt, configs/primitives/spiralling_s3.txt]"}
  lut:
    backend: lut
    set: {children: "[configs/primitives/pushing_s4.txt, configs/primitives/spiralling_s3.txt]"}
trials: {repeats: 10, seed: 7}
metrics: [fitness, success, scored]
bootstrap: 2000
