# Ball homing, the previous session's first transfer: four lut best-of-runs (seeds 1, 3, 4, 6 of
# configs/ball_homing.yaml) carried to bullet, both backends drawing the virtual sensors from the
# characterisation tables (the physics part of the gap only).
# Regenerates docs/results/transfer-homing/study: evoball study configs/studies/results/transfer_homing.yaml --out runs/results/transfer_homing --threads 2
config: configs/ball_homing.yaml
controllers:
  - docs/results/transfer-homing/controllers/homing-s?.sexpr
conditions:
  sim: {backend: lut}
  reality: {backend: bullet}
trials: {repeats: 3, seed: 7}
metrics: [fitness, success, steps_to_ball]
bootstrap: 2000
