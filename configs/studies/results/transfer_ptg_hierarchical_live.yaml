# Push to goal, hierarchical (over the earlier spiralling primitive): lut to bullet, live sensors.
# Regenerates docs/results/transfer-ptg-hierarchical-live/study/ (tools/check_results configs/studies/results/transfer_ptg_hierarchical_live.yaml checks it):
# evoball study configs/studies/results/transfer_ptg_hierarchical_live.yaml --out runs/results/transfer_ptg_hierarchical_live --threads 2
config: configs/push_to_goal_hierarchical.yaml
controllers:
  - docs/results/transfer-ptg-hierarchical-live/controllers/*.sexpr
conditions:
  sim:
    backend: lut
    set: {children: "[configs/primitives/pushing_s4.txt, configs/primitives/spiralling_s3.txt]"}
  reality:
    backend: bullet
    set: {sensors.source: live, sensors.ball_detector: docs/results/sensors/ball_detector.yaml,
      sensors.goal_detector: docs/results/sensors/goal_detector.yaml,
      sensors.ball_position: docs/results/sensors/ball_position.yaml, children: "[configs/primitives/pushing_s4.txt, configs/primitives/spiralling_s3.txt]"}
trials: {repeats: 10, seed: 7}
metrics: [fitness, success, scored]
bootstrap: 2000
