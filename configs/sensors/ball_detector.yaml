# The ball detector (thesis sections 6.3, 7.1.1): steady-state GP over the classifier language
# with PIXEL access and MAX/MIN on 32-pixel images (16 and 64 possible); no edge function:
# EDGE1 makes no difference here (10 seeds, test split: 0.9149 with it against 0.9153 without,
# Student p = 0.95; docs/results/chapter7-sensors/), so the smaller function set is kept; fitness
# is the proportion of the mixed training set (30% ball, 30% goal, 20% both, 20% background)
# classified correctly; the validation set chooses the sensor and stops on a downturn.
# `evoball sensor train configs/sensors/ball_detector.yaml --dataset DIR --out DIR`
sensor: ball_detector
name: ball_detector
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
  with_edge1: false        # EDGE1 = I(x+1) - I(x), eq. 7.2 (ablation/ball_detector_edge1.yaml)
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
