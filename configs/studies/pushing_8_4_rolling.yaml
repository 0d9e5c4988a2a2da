# Thesis 8.4.1's remedy on a ball that rolls: do pushers evolved with lut's noisy rolling ball
# transfer better than the box-model ones when bullet's ball rolls further? The 21 best-of-runs
# that configs/studies/pushing_8_4.yaml evolved (copied to docs/results/pushing-8-4/controllers/)
# in lut (box, the reference) and in bullet over the rolling-resistance range of
# configs/studies/ball_sensitivity_pushing.yaml (bullet's default 0.02 is an order-of-magnitude
# assumption, docs/bullet.md: a decade either side), 6 starts x 5 repeats, held-out seeds.
# evoball study configs/studies/pushing_8_4_rolling.yaml --out runs/studies/pushing_8_4_rolling --threads 2
config: configs/ball_pushing.yaml
controllers:
  - docs/results/pushing-8-4/controllers/*.sexpr
conditions:
  lut: {backend: lut}
  bullet: {backend: bullet}
factors:
  - {key: bullet.ball_rolling_resistance, values: [0.002, 0.0063, 0.02, 0.063, 0.2],
     conditions: [bullet]}
trials: {repeats: 5, seed: 2085}
metrics: [fitness, success, straightness, ball_speed_mps]
bootstrap: 2000
