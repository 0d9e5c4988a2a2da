# Ball homing on the six corner and side starts only: the thesis's first homing run (section 8.3),
# whose controllers over-fitted the training set (circling search, no collision avoidance).
# Otherwise as configs/ball_homing.yaml: get within tau = 66 mm (centre to centre) of the
# ball as fast as possible; fitness = steps remaining when reached (equation 8.1).
# Terminal set: ball detector and the 8 IRs (figure 8.1). Docs: docs/experiments.md.
task: ball_homing
backend: lut
seed: 1
lut:
  ball_model: box
fitness:
  tau_m: 0.066
trials:
  steps: 200          # T
  repeats: 3          # three runs of each start (noisy ball detector; table 8.1)
  # each start's worst repeat, averaged over the starts: the thesis combined by mean (section 8.1)
  # and discusses the worst score for robustness (section 3.4); with mean, lucky evaluations of
  # controllers that hit a wall in 1-2% of trials win the run (docs/experiments.md, "Reliability")
  combination: mean_of_min
  # best-of-run by re-evaluation (docs/experiments.md, "Reliability"): the run's best and the
  # fittest distinct final members, 10 in all, each on 6 starts x 10 repeats; used by
  # `evoball eval --select-from RUN` (Experiment::SelectBestOfRun)
  select_candidates: 10
  select_repeats: 10
  ball_m: [0.4, 0.35] # the centre spot
  starts:
    # six starts tending to be distanced from the ball
    - {x_m: 0.12, y_m: 0.12, heading_deg: 0}
    - {x_m: 0.68, y_m: 0.12, heading_deg: 90}
    - {x_m: 0.68, y_m: 0.58, heading_deg: 180}
    - {x_m: 0.12, y_m: 0.58, heading_deg: -90}
    - {x_m: 0.10, y_m: 0.35, heading_deg: 180}
    - {x_m: 0.70, y_m: 0.35, heading_deg: 90}
gp:                   # table 8.1
  population: 30
  generations: 50
  loop: steady_state
  max_depth_new: 5
  max_depth_crossover: 8
  max_mutation_depth: 3
  tournament: 2
  crossover_any: 0.2
  crossover_function: 0.2
  copy: 0.15
  mutation: 0.45
  parsimony: 0.0
