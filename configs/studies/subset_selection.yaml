# Thesis 8.1: "subset selection of the training trials injects a lot of noise into the
# evolutionary process". Ball homing (configs/ball_homing.yaml: 8 starts x 3 repeats,
# mean_of_min, population 30, 50 generations, steady state) evolved with
# trials.subset_starts 2, 4 and 0 (all 8 starts each generation), seeds 1-5 each. Best-of-run
# re-selection is off in all three (trials.select_candidates: 0), so each best-of-run is the
# evolution's best individual and its training fitness is stats.csv's highest `best`. The 15
# best-of-runs are then re-tested in lut on every start x 9 repeats of held-out trials (study
# seed 8101). Results: docs/results/subset-selection/ (command and analysis there).
config: configs/ball_homing.yaml
evolve:
  - {name: subset2, config: configs/ball_homing.yaml, seed_range: [1, 5],
    set: {trials.subset_starts: 2, trials.select_candidates: 0}}
  - {name: subset4, config: configs/ball_homing.yaml, seed_range: [1, 5],
    set: {trials.subset_starts: 4, trials.select_candidates: 0}}
  - {name: all8, config: configs/ball_homing.yaml, seed_range: [1, 5],
    set: {trials.subset_starts: 0, trials.select_candidates: 0}}
conditions:
  lut: {backend: lut}
trials: {repeats: 9, seed: 8101}
metrics: [fitness, success]
bootstrap: 2000
