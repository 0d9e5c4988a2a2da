# Thesis section 8.3: the evolved homers beat "forward when the ball is seen, turn otherwise"
# (their noise-driven switching, IR6 >= IR1 acting as a random bit in the open, keeps the path to a
# flickering ball about straight). Four hand-written controllers of that rule (spin or pivot, to
# the right or the left, when the ball detector is silent; docs/results/homing-8-3/hand/) against
# the best-of-runs of docs/results/homing-8-3 evolved with the thesis's `mean` combination and
# with the shipped `mean_of_min`, on the 8 starts x 5 repeats, in lut and in bullet with the
# live camera sensors of homing_8_3.yaml, on trial seeds no evolution or selection saw.
# evoball study configs/studies/homing_hand_written.yaml --out runs/studies/homing_hand_written --threads 2
config: configs/ball_homing.yaml
controllers:
  - docs/results/homing-8-3/hand/seen-forward-else-spin-right.sexpr
  - docs/results/homing-8-3/hand/seen-forward-else-spin-left.sexpr
  - docs/results/homing-8-3/hand/seen-forward-else-pivot-right.sexpr
  - docs/results/homing-8-3/hand/seen-forward-else-pivot-left.sexpr
  - docs/results/homing-8-3/controllers/mean-s*.sexpr
  - docs/results/homing-8-3/controllers/mean_of_min-s*.sexpr
conditions:
  lut: {backend: lut}
  bullet:
    backend: bullet
    set: {sensors.source: live, sensors.ball_detector: docs/results/sensors/ball_detector.yaml,
      sensors.goal_detector: docs/results/sensors/goal_detector.yaml,
      sensors.ball_position: docs/results/sensors/ball_position.yaml}
trials: {repeats: 5, seed: 8300}
metrics: [fitness, success, steps_to_ball, steps]
bootstrap: 2000
