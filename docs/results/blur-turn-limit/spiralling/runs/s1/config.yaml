task: ball_spiralling
backend: lut
seed: 1
lut:
  ball_model: impossiball
fitness:
  sectors: 8
  limit_threshold: 0.5
  visit_max_distance_m: 0.12
trials:
  steps: 200
  repeats: 1
  combination: mean
  select_candidates: 20
  select_repeats: 5
  ball_m: [0.4, 0.35]
  starts:
    - {x_m: 0.3370, y_m: 0.3500, heading_deg: 0}
    - {x_m: 0.4000, y_m: 0.4130, heading_deg: -120}
    - {x_m: 0.4000, y_m: 0.2870, heading_deg: 120}
    - {x_m: 0.4630, y_m: 0.3500, heading_deg: 180}
    - {x_m: 0.3555, y_m: 0.3945, heading_deg: -105}
    - {x_m: 0.4445, y_m: 0.3055, heading_deg: -165}
gp:
  population: 400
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
world:
  robot:
    max_turn_dps: 45
