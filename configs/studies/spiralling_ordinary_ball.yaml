# Thesis section 8.5: "before the impossiball, pushing the ball off-centre round a circle
# satisfied equation 8.3 (the robot processing round the ball)". Spiralling evolved with an
# ordinary ball (lut's box model, the one every other task trains with) instead of the
# impossiball, at the shipped GP setting, seeds 1-3; their best-of-runs and the shipped
# (impossiball) config's best-of-runs of seeds 1, 2, 4, 5 (spirallers in
# docs/results/spiralling-search, table 8.2) on the six starts x 10 repeats, in lut with the box
# ball and with the impossiball, on trial seeds no evolution or selection saw. Pushing the ball
# round shows as a long ball path (ball_path_m) with the sectors visited (success); orbiting a
# ball that stays put, as a short one.
# evoball study configs/studies/spiralling_ordinary_ball.yaml --out runs/studies/spiralling_ordinary_ball --threads 2
config: configs/ball_spiralling.yaml
controllers:
  - docs/results/spiralling-search/table-8-2/controllers/shipped-s1.sexpr
  - docs/results/spiralling-search/table-8-2/controllers/shipped-s2.sexpr
  - docs/results/spiralling-search/table-8-2/controllers/shipped-s4.sexpr
  - docs/results/spiralling-search/table-8-2/controllers/shipped-s5.sexpr
evolve:
  - {name: box_ball, config: configs/ball_spiralling.yaml, seed_range: [1, 3],
     set: {lut.ball_model: box}}
conditions:
  lut_box: {backend: lut, set: {lut.ball_model: box}}
  lut_impossiball: {backend: lut}
trials: {repeats: 10, seed: 8500}
metrics: [success, fitness, steps, ball_path_m, ball_revolutions, spins]
bootstrap: 1000
