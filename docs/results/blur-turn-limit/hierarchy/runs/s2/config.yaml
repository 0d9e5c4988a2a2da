task: push_to_goal_hierarchical
backend: lut
seed: 2
lut:
  ball_model: box
  end_on_ball_in_goal: true
fitness:
  goal_scale_m: 0.5
children: [configs/primitives/pushing_s4.txt, configs/primitives/spiralling_limit45_s5.txt]
trials:
  steps: 500
  repeats: 1
  combination: mean
  ball_m: [0.4, 0.35]
  starts:
    - {x_m: 0.3370, y_m: 0.3500, heading_deg: 0}
    - {x_m: 0.4000, y_m: 0.4130, heading_deg: -120}
    - {x_m: 0.4000, y_m: 0.2870, heading_deg: 120}
    - {x_m: 0.4630, y_m: 0.3500, heading_deg: 180}
    - {x_m: 0.3555, y_m: 0.3945, heading_deg: -105}
    - {x_m: 0.4445, y_m: 0.3055, heading_deg: -165}
gp:
  population: 40
  generations: 40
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
    width: 4
    height: 1
sensor_tables:
  ball_detector: data/sensors/trained/ball_detector_table.yaml
  goal_detector: data/sensors/trained/goal_detector_table.yaml
  ball_position: data/sensors/trained/ball_position_table.yaml
world:
  robot:
    max_turn_dps: 45
