# Is the loss in bullet the ball's doing? lut with a rolling ball (monolithic push to goal) against bullet.
# Regenerates docs/results/ball-model-ablation/study-monolithic/ (tools/check_results configs/studies/results/ball_model_ablation_monolithic.yaml checks it):
# evoball study configs/studies/results/ball_model_ablation_monolithic.yaml --out runs/results/ball_model_ablation_monolithic --threads 2
config: configs/push_to_goal_monolithic.yaml
controllers:
  - docs/results/blur-ablation/controllers/ptg-mono-s?.sexpr
conditions:
  lut_ball:
    backend: lut
    set: {lut.ball_model: ball}
  reality:
    backend: bullet
    set: {sensors.source: live, sensors.ball_detector: docs/results/sensors/ball_detector.yaml,
      sensors.goal_detector: docs/results/sensors/goal_detector.yaml,
      sensors.ball_position: docs/results/sensors/ball_position.yaml}
trials: {repeats: 10, seed: 7}
metrics: [fitness, success, scored]
bootstrap: 2000
