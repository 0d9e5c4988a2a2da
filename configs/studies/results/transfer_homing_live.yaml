# Ball homing: the eight lut best-of-runs carried to bullet with live sensors.
# Regenerates docs/results/transfer-homing-live/study/ (tools/check_results configs/studies/results/transfer_homing_live.yaml checks it):
# evoball study configs/studies/results/transfer_homing_live.yaml --out runs/results/transfer_homing_live --threads 2
config: configs/ball_homing.yaml
controllers:
  - docs/results/transfer-homing-live/controllers/*.sexpr
conditions:
  sim: {backend: lut}
  reality:
    backend: bullet
    set: {sensors.source: live, sensors.ball_detector: docs/results/sensors/ball_detector.yaml,
      sensors.goal_detector: docs/results/sensors/goal_detector.yaml,
      sensors.ball_position: docs/results/sensors/ball_position.yaml}
trials: {repeats: 3, seed: 7}
metrics: [fitness, success, steps_to_ball]
bootstrap: 2000
