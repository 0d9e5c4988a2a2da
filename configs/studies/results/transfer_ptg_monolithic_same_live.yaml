# Push to goal, monolithic with the hierarchical runs' GP parameters: lut to bullet, live sensors.
# Regenerates docs/results/transfer-ptg-monolithic-same-live/study/ (tools/check_results configs/studies/results/transfer_ptg_monolithic_same_live.yaml checks it):
# evoball study configs/studies/results/transfer_ptg_monolithic_same_live.yaml --out runs/results/transfer_ptg_monolithic_same_live --threads 2
config: configs/push_to_goal_monolithic.yaml
controllers:
  - docs/results/transfer-ptg-monolithic-same-live/controllers/*.sexpr
conditions:
  sim: {backend: lut}
  reality:
    backend: bullet
    set: {sensors.source: live, sensors.ball_detector: docs/results/sensors/ball_detector.yaml,
      sensors.goal_detector: docs/results/sensors/goal_detector.yaml,
      sensors.ball_position: docs/results/sensors/ball_position.yaml}
trials: {repeats: 10, seed: 7}
metrics: [fitness, success, scored]
bootstrap: 2000
