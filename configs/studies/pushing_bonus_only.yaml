# Thesis section 8.4, note 4 ("with the wall bonus the rest of the fitness function is
# unnecessary") on held-out trials: seven pushing runs evolved in lut with the shipped fitness
# (equation 8.2 with alpha, beta, gamma = 0.6, 0.2, 0.2 plus the wall bonus) and seven with the
# wall bonus alone (alpha = beta = gamma = 0: a trial scores T - t when the ball first touches a
# wall, nothing otherwise), their best-of-runs re-tested on the six starts x 5 repeats in lut
# (ball as a box) and in bullet, on trial seeds no evolution or selection saw (the same seed as
# pushing_8_4.yaml, so its wall_bonus cells are that study's). Every controller is scored with
# the shipped fitness, so both sets are judged by one yardstick.
# evoball study configs/studies/pushing_bonus_only.yaml --out runs/studies/pushing_bonus_only --threads 2
config: configs/ball_pushing.yaml
evolve:
  - {name: wall_bonus, config: configs/ball_pushing.yaml, seed_range: [1, 7]}
  - {name: bonus_only, config: configs/ball_pushing.yaml, seed_range: [1, 7],
     set: {fitness.alpha: 0, fitness.beta: 0, fitness.gamma: 0}}
conditions:
  lut: {backend: lut}
  bullet: {backend: bullet}
trials: {repeats: 5, seed: 2084}
metrics: [fitness, success, steps, ball_path_m, straightness, ball_speed_mps]
bootstrap: 2000
