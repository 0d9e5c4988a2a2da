# The goal detector (thesis section 7.1.3): as the ball detector, with depth limit 14, trained
# and validated on the goal detector's sets (50% goal, 30% ball, 20% background).
# `evoball sensor train configs/sensors/goal_detector.yaml --dataset DIR --out DIR`
sensor: goal_detector
name: goal_detector
seed: 1
train_split: goal_train
validation_split: goal_validation
patience: 15
anomalous_share: 0.75
remove_anomalous: false
baselines: true
report_splits: [validation]  # also scored on the mixed validation set (30/30/20/20; Done-when 2)
intensity_scale: 0.12156862745098039  # grey 255 -> 31: intensities share the index constants' range
language:
  pixels: 32
  with_minmax: true
  with_edge1: true
  with_edge2: false
gp:
  population: 1000
  generations: 50
  loop: steady_state
  tournament: 4
  max_depth_new: 6
  max_depth_crossover: 14  # depth limit 14 for the goal detector
  crossover_any: 0.2
  crossover_function: 0.15
  copy: 0.15
  mutation: 0.5
