# Ablation: the ball detector with the first-order edge function EDGE1 (eq. 7.2, section 7.1.1).
# Otherwise identical to configs/sensors/ball_detector.yaml.
sensor: ball_detector
name: ball_detector_edge1
seed: 1
train_split: train
validation_split: validation
patience: 15               # generations without a better validation score before stopping
anomalous_share: 0.75      # section 7.1.1: misclassified by >= 75% of the final population
remove_anomalous: false
baselines: true            # OpenCV decision tree, random forest, MLP, SVM on the same data
intensity_scale: 0.12156862745098039  # grey 255 -> 31: intensities share the index constants' range
language:
  pixels: 32               # 16 and 64 are options (section 7.1.1)
  with_minmax: true        # MAX and MIN terminals (table 7.1)
  with_edge1: true         # EDGE1 = I(x+1) - I(x), eq. 7.2
  with_edge2: false        # EDGE2, eq. 7.1 (no significant gain in the thesis)
gp:
  population: 1000
  generations: 50
  loop: steady_state
  tournament: 4
  max_depth_new: 6
  max_depth_crossover: 8   # depth limit 8 for the ball detector
  crossover_any: 0.2       # operator probabilities 0.2 / 0.15 / 0.15 / 0.5 (section 7.1.1)
  crossover_function: 0.15
  copy: 0.15
  mutation: 0.5
