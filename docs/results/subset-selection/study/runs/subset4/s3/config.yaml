task: ball_homing
backend: lut
seed: 3
lut:
  ball_model: box
fitness:
  tau_m: 0.066
trials:
  steps: 200
  repeats: 3
  combination: mean_of_min
  select_candidates: 0
  select_repeats: 10
  ball_m: [0.4, 0.35]
  starts:
    - {x_m: 0.12, y_m: 0.12, heading_deg: 0}
    - {x_m: 0.68, y_m: 0.12, heading_deg: 90}
    - {x_m: 0.68, y_m: 0.58, heading_deg: 180}
    - {x_m: 0.12, y_m: 0.58, heading_deg: -90}
    - {x_m: 0.10, y_m: 0.35, heading_deg: 180}
    - {x_m: 0.70, y_m: 0.35, heading_deg: 90}
    - {x_m: 0.40, y_m: 0.0785, heading_deg: -90}
    - {x_m: 0.15, y_m: 0.6215, heading_deg: 150}
  subset_starts: 4
gp:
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
