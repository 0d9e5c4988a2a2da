# Motion blur in bullet (hierarchical push to goal): still frames (reference) against blurred
# frames and against lut, same trial seeds.
# Regenerates docs/results/blur-ablation/study-hierarchical/ (tools/check_results configs/studies/results/blur_ablation_hierarchical.yaml checks it):
# evoball study configs/studies/results/blur_ablation_hierarchical.yaml --out runs/results/blur_ablation_hierarchical --threads 2
config: configs/push_to_goal_hierarchical.yaml
controllers:
  - docs/results/blur-ablation/controllers/ptg-hier-s?.sexpr
conditions:
  still:
    backend: bullet
    set: {sensors.source: live, sensors.ball_detector: docs/results/sensors/ball_detector.yaml,
      sensors.goal_detector: docs/results/sensors/goal_detector.yaml,
      sensors.ball_position: docs/results/sensors/ball_position.yaml, camera.blur.enabled: false, children: "[configs/primitives/pushing_s4.txt, configs/primitives/spiralling_s3.txt]"}
  blur:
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
