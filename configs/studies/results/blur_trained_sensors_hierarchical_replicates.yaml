# Three more samples of the spinning-trained against the static-trained goal detector
# (hierarchical push to goal, bullet with live sensors and blur): as
# blur_trained_sensors_hierarchical.yaml without lut, 30 repeats per start instead of 10 and
# study seed 8, so that repeats 0-9, 10-19 and 20-29 are three independent samples of that
# study's size (paired.py --split 3).
# Regenerates docs/results/blur-trained-sensors/study-hierarchical-replicates: evoball study configs/studies/results/blur_trained_sensors_hierarchical_replicates.yaml --out runs/results/blur_trained_sensors_hierarchical_replicates --threads 2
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
trials: {repeats: 30, seed: 8}
metrics: [fitness, success, scored]
bootstrap: 2000
