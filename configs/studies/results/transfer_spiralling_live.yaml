# Ball spiralling: the lut best-of-runs carried to bullet with live sensors.
# Regenerates docs/results/transfer-spiralling-live/study/ (tools/check_results configs/studies/results/transfer_spiralling_live.yaml checks it):
# evoball study configs/studies/results/transfer_spiralling_live.yaml --out runs/results/transfer_spiralling_live --threads 2
config: configs/ball_spiralling.yaml
controllers:
  - docs/results/transfer-spiralling-live/controllers/*.sexpr
conditions:
  sim: {backend: lut}
  reality:
    backend: bullet
    set: {sensors.source: live, sensors.ball_detector: docs/results/sensors/ball_detector.yaml,
      sensors.goal_detector: docs/results/sensors/goal_detector.yaml,
      sensors.ball_position: docs/results/sensors/ball_position.yaml}
trials: {repeats: 5, seed: 7}
metrics: [fitness, success, ball_revolutions, spins_per_revolution]
bootstrap: 2000
