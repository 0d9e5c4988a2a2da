# Ball spiralling (thesis section 8.5): face the ball from every direction, quickly;
# fitness = 0.5 T s_v / S + 0.5 (T - t_terminate) (equation 8.3). The random, sensitive
# "impossiball" makes pushing infeasible. Terminal set: the 8 IRs. Docs: docs/experiments.md.
task: ball_spiralling
backend: lut
seed: 1
lut:
  ball_model: impossiball
fitness:
  sectors: 8                  # S
  limit_threshold: 0.5        # front IR activation (mean of IR 2 and 3) that marks a visit
  visit_max_distance_m: 0.12  # ... with the robot centre within 12 cm of the ball centre
trials:
  steps: 200
  repeats: 1
  combination: mean
  select_candidates: 20       # best-of-run re-selected from the 20 fittest on 6 starts x 5 repeats
  select_repeats: 5
  ball_m: [0.4, 0.35]
  starts:                     # as ball pushing
    - {x_m: 0.3370, y_m: 0.3500, heading_deg: 0}
    - {x_m: 0.4000, y_m: 0.4130, heading_deg: -120}
    - {x_m: 0.4000, y_m: 0.2870, heading_deg: 120}
    - {x_m: 0.4630, y_m: 0.3500, heading_deg: 180}
    - {x_m: 0.3555, y_m: 0.3945, heading_deg: -105}
    - {x_m: 0.4445, y_m: 0.3055, heading_deg: -165}
gp:
  # The thesis ran population 40 on a 4x1 cellular grid for 50 generations ("the power of the GP
  # had to be turned up"). In this simulator that evolves no spiraller (0 of seeds 1-8, also at
  # population 160, 400 or 1,000 on one island). Four islands of 400 on 20x20 cellular grids,
  # tournament 4 (the thesis's push-to-goal pressure) and 100 generations do: all of seeds 1-16
  # visit all sectors in most fresh trials. Measurements: docs/experiments.md.
  population: 400             # per island
  generations: 100
  loop: steady_state
  max_depth_new: 5
  max_depth_crossover: 8
  max_mutation_depth: 3
  tournament: 4
  crossover_any: 0.2
  crossover_function: 0.2
  copy: 0.15
  mutation: 0.45
  cellular:
    enabled: true
    width: 20
    height: 20
  islands:
    count: 4
    migration_interval: 10
    migrants: 2
