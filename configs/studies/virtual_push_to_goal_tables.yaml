# The virtual-sensor push-to-goal controllers of virtual_push_to_goal.yaml (copied into
# docs/results/pixel-vs-virtual/controllers/) in lut and in bullet with the sensor tables they
# were evolved on (sensors.source: tables, no camera), to set beside virtual_push_to_goal.yaml's
# bullet with the live trained sensors on OSMesa frames: separates the backends' dynamics from
# the detector's simulated form in the transfer gap (docs/results/pixel-vs-virtual,
# "Push-to-goal"). The same study seed, so the same held-out trials.
config: configs/push_to_goal_monolithic.yaml
controllers:
  - docs/results/pixel-vs-virtual/controllers/ptg-virtual-s*.sexpr
conditions:
  sim: {backend: lut}
  bullet_tables: {backend: bullet, set: {sensors.source: tables}}
trials:
  repeats: 3
  seed: 2026
metrics: [fitness, success, steps_to_score]
bootstrap: 2000
