# Motion blur in bullet (monolithic push to goal): still frames (reference) against blurred
# frames and against lut, same trial seeds.
# Regenerates docs/results/blur-ablation/study-monolithic/ (tools/check_results configs/studies/results/blur_ablation_monolithic.yaml checks it):
# evoball study configs/studies/results/blur_ablation_monolithic.yaml --out runs/results/blur_ablation_monolithic --threads 2
config: configs/push_to_goal_monolithic.yaml
controllers:
  - docs/results/blur-ablation/controllers/ptg-mono-s?.sexpr
conditions:
  still:
    backend: bullet
    set: {sensors.source: live, sensors.ball_detector: docs/results/sensors/ball_detector.yaml,
      sensors.goal_detector: docs/results/sensors/goal_detector.yaml,
      sensors.ball_position: docs/results/sensors/ball_position.yaml, camera.blur.enabled: false}
  blur:
    backend: bullet
    set: {sensors.source: live, sensors.ball_detector: docs/results/sensors/ball_detector.yaml,
      sensors.goal_detector: docs/results/sensors/goal_detector.yaml,
      sensors.ball_position: docs/results/sensors/ball_position.yaml}
  lut: {backend: lut}
trials: {repeats: 10, seed: 7}
metrics: [fitness, success, scored]
bootstrap: 2000
