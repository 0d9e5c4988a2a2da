# Thesis section 8.3 and 8.3.1 (ball homing) on held-out trials: eight homing runs per
# protocol evolved in lut by this study, their best-of-runs re-tested on 8 starts x 3 repeats
# (the thesis's 8.3.1 test) in lut and in bullet with the live virtual sensors of
# docs/results/sensors/, on trial seeds no evolution or selection saw.
#   mean, mean_of_min: the eight training starts, fitness combined by the thesis's `mean`
#     (section 8.1) and by the shipped `mean_of_min` (configs/ball_homing.yaml);
#   corners_mean, corners_mean_of_min: the over-fitting run of 8.3, trained on the six starts
#     away from the walls only (configs/ball_homing_corners.yaml); its trials from starts 6 and
#     7 (5 cm from a wall) are out of its training set.
# evoball study configs/studies/homing_8_3.yaml --out runs/studies/homing_8_3 --threads 2
config: configs/ball_homing.yaml
evolve:
  - {name: mean, config: configs/ball_homing.yaml, seed_range: [1, 8],
     set: {trials.combination: mean}}
  - {name: mean_of_min, config: configs/ball_homing.yaml, seed_range: [1, 8]}
  - {name: corners_mean, config: configs/ball_homing_corners.yaml, seed_range: [1, 8],
     set: {trials.combination: mean}}
  - {name: corners_mean_of_min, config: configs/ball_homing_corners.yaml, seed_range: [1, 8]}
conditions:
  lut: {backend: lut}
  bullet:
    backend: bullet
    set: {sensors.source: live, sensors.ball_detector: docs/results/sensors/ball_detector.yaml,
      sensors.goal_detector: docs/results/sensors/goal_detector.yaml,
      sensors.ball_position: docs/results/sensors/ball_position.yaml}
trials: {repeats: 3, seed: 2083}
metrics: [fitness, success, steps_to_ball, steps]
bootstrap: 2000
