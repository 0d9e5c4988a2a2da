# Motion blur across light levels (thesis 8.6.1): hierarchical push-to-goal over the current
# primitives (configs/primitives/pushing_s4.txt and spiralling_s6.txt, the config's children),
# the arbitrators re-evolved here in lut with the characterisation tables of the shipped trained
# sensors (data/sensors/trained/*_table.yaml, seeds 1-8, into DIR/runs/hier/), then deployed in
# bullet with the same trained sensors running live on the rendered camera, with motion blur
# (`blur`) and with still frames (`still`), at four light levels (the iris integrates about
# 0.05 s / light: 0.05, 0.083, 0.125, 0.2 s), and in lut with the tables they were evolved with.
# The reference is `still`: each blur level is compared with the still frames at the same light.
# Results: docs/results/blur-light-hierarchical/ (command there).
config: configs/push_to_goal_hierarchical.yaml
evolve:
  - name: hier
    config: configs/push_to_goal_hierarchical.yaml
    seed_range: [1, 8]
    set: {sensor_tables.ball_detector: data/sensors/trained/ball_detector_table.yaml,
      sensor_tables.goal_detector: data/sensors/trained/goal_detector_table.yaml,
      sensor_tables.ball_position: data/sensors/trained/ball_position_table.yaml}
conditions:
  still:
    backend: bullet
    set: {sensors.source: live, camera.blur.enabled: false}
  blur:
    backend: bullet
    set: {sensors.source: live}
  lut:
    backend: lut
    set: {sensor_tables.ball_detector: data/sensors/trained/ball_detector_table.yaml,
      sensor_tables.goal_detector: data/sensors/trained/goal_detector_table.yaml,
      sensor_tables.ball_position: data/sensors/trained/ball_position_table.yaml}
factors:
  - {key: sensors.light_level, values: [1.0, 0.6, 0.4, 0.25], conditions: [still, blur]}
trials: {repeats: 5, seed: 8061}
metrics: [fitness, success, scored, steps_to_score]
bootstrap: 2000
