# Thesis 8.7's proposed fix, second step: does the hierarchy survive motion blur when its
# spiralling primitive was re-evolved under the rotation-speed limit? As
# blur_light_hierarchical.yaml (the same conditions, light levels, trial seeds and sensors), with
# the spiralling child replaced by the best of the limited spirallers of
# spiralling_turn_limit.yaml (configs/primitives/spiralling_limit45_s5.txt; how it was chosen:
# docs/results/blur-turn-limit/README.md) and the limit in force for the whole robot, in the
# arbitrators' evolution and in every condition (the limit is a property of the robot, so it
# holds for the pushing child too). Still frames run at the normal light only: in
# blur_light_hierarchical.yaml they gave the same trials at all four light levels (the iris
# compensates), so each blur level is compared with them.
# Results: docs/results/blur-turn-limit/ (command there).
config: configs/push_to_goal_hierarchical.yaml
evolve:
  - name: hier
    config: configs/push_to_goal_hierarchical.yaml
    seed_range: [1, 8]
    set: {sensor_tables.ball_detector: data/sensors/trained/ball_detector_table.yaml,
      sensor_tables.goal_detector: data/sensors/trained/goal_detector_table.yaml,
      sensor_tables.ball_position: data/sensors/trained/ball_position_table.yaml,
      world.robot.max_turn_dps: 45,
      children: "[configs/primitives/pushing_s4.txt, configs/primitives/spiralling_limit45_s5.txt]"}
conditions:
  still:
    backend: bullet
    set: {sensors.source: live, camera.blur.enabled: false, world.robot.max_turn_dps: 45,
      children: "[configs/primitives/pushing_s4.txt, configs/primitives/spiralling_limit45_s5.txt]"}
  blur:
    backend: bullet
    set: {sensors.source: live, world.robot.max_turn_dps: 45,
      children: "[configs/primitives/pushing_s4.txt, configs/primitives/spiralling_limit45_s5.txt]"}
  lut:
    backend: lut
    set: {sensor_tables.ball_detector: data/sensors/trained/ball_detector_table.yaml,
      sensor_tables.goal_detector: data/sensors/trained/goal_detector_table.yaml,
      sensor_tables.ball_position: data/sensors/trained/ball_position_table.yaml,
      world.robot.max_turn_dps: 45,
      children: "[configs/primitives/pushing_s4.txt, configs/primitives/spiralling_limit45_s5.txt]"}
factors:
  - {key: sensors.light_level, values: [1.0, 0.6, 0.4, 0.25], conditions: [blur]}
trials: {repeats: 5, seed: 8061}
metrics: [fitness, success, scored, steps_to_score]
bootstrap: 2000
