# Table 8.2 (thesis 8.5.1) under its protocol: spins per ball revolution and control steps per
# ball revolution of the shipped config's spirallers, in lut and in bullet, over trials long
# enough for about 10 revolutions. The shipped config (configs/ball_spiralling.yaml, its full GP
# budget) is evolved for seeds 1-16 here (docs/experiments.md's 16 passing runs); seed 6's
# best-of-run is configs/primitives/spiralling_s6.txt, tree for tree. `check`: the usual
# 200-step trials (6 starts x 10 repeats) that say which best-of-runs are spirallers (success:
# all sectors within T). `lut`, `bullet`: 4,000-step
# trials (6 starts x 2 repeats) with fitness.limit_threshold 1, which no IR reading exceeds, so
# no sector is ever visited and a trial runs its full length unless the robot hits a wall (the
# fitness does not feed back into the controller: only the trial length changes).
# Command: evoball study configs/studies/spiralling_table_8_2.yaml --out runs/spiralling_table_8_2 --threads 2
# then tools/spiral_table82.py runs/spiralling_table_8_2 (docs/results/spiralling-search/README.md).
config: configs/ball_spiralling.yaml
evolve:
  - {name: shipped, config: configs/ball_spiralling.yaml, seed_range: [1, 16]}
conditions:
  lut: {backend: lut, set: {trials.steps: 4000, trials.repeats: 2, fitness.limit_threshold: 1}}
  bullet: {backend: bullet, set: {trials.steps: 4000, trials.repeats: 2, fitness.limit_threshold: 1}}
  check: {backend: lut, set: {trials.repeats: 10}}
trials: {seed: 2026}
metrics: [success, fitness, steps, ball_revolutions, spins, spins_per_revolution, steps_per_revolution]
bootstrap: 1000
