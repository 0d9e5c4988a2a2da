# The reality gap of ball homing (docs/studies.md): the eight shipped best-of-runs of
# configs/ball_homing.yaml (evolved in lut, seeds 1-8) in lut (the simulator they were evolved
# in) and in bullet (the stand-in reality), on the config's 8 starts x 3 repeats each, with trial
# seeds held out from every evolution and selection seed.
config: configs/ball_homing.yaml
controllers:
  - docs/results/transfer-homing-live/controllers/homing-s*.sexpr
conditions:
  sim: {backend: lut}
  reality: {backend: bullet}
trials:
  repeats: 3
  seed: 2026
metrics: [fitness, success, steps_to_ball]
bootstrap: 2000
