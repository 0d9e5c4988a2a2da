# Thesis section 8.4 and 8.4.1 (ball pushing) on held-out trials: seven pushing runs per
# protocol (the thesis made seven) evolved in lut by this study, their best-of-runs re-tested on
# the six starts x 5 repeats in lut (ball as a box, the thesis's training model), in lut with the
# noisy rolling ball and in bullet, on trial seeds no evolution or selection saw. Every
# controller is scored with the shipped fitness (equation 8.2 with the wall bonus).
#   wall_bonus: configs/ball_pushing.yaml (equation 8.2 plus a full score for every step left
#     once the ball is pushed into a wall);
#   no_wall_bonus: equation 8.2 alone (the thesis's "initial runs": a wall contact ends the trial
#     and stops the fitness accumulating);
#   noisy_ball: evolved with lut's rolling ball model (section 5.1) with section 8.4.1's heading
#     and pushing-direction noise of 15 and 5 degrees (lut.ball defaults).
# evoball study configs/studies/pushing_8_4.yaml --out runs/studies/pushing_8_4 --threads 2
config: configs/ball_pushing.yaml
evolve:
  - {name: wall_bonus, config: configs/ball_pushing.yaml, seed_range: [1, 7]}
  - {name: no_wall_bonus, config: configs/ball_pushing.yaml, seed_range: [1, 7],
     set: {fitness.wall_bonus: false}}
  - {name: noisy_ball, config: configs/ball_pushing.yaml, seed_range: [1, 7],
     set: {lut.ball_model: ball}}
conditions:
  lut: {backend: lut}
  lut_noisy_ball: {backend: lut, set: {lut.ball_model: ball}}
  bullet: {backend: bullet}
trials: {repeats: 5, seed: 2084}
metrics: [fitness, success, steps, ball_path_m, straightness, ball_speed_mps]
bootstrap: 2000
