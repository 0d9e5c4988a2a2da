# Virtual-sensor monolithic push-to-goal, the other side of pixel_push_to_goal.yaml
# (docs/results/pixel-vs-virtual, "Push-to-goal"): the study evolves
# configs/push_to_goal_monolithic.yaml (GE comparisons over the IRs and the goal detector, read
# from the thesis's characterisation table) in lut for seeds 1-8 at the same budget as the pixel
# side (population 400, 25 steady-state generations), then runs the eight best-of-runs on fresh
# trials in lut and carries them to bullet with live sensors (the OSMesa camera with motion blur,
# the trained sensors on its frames).
config: configs/push_to_goal_monolithic.yaml
evolve:
  - {name: virtual, config: configs/push_to_goal_monolithic.yaml, seed_range: [1, 8], set: {gp.generations: 25}}
conditions:
  sim: {backend: lut}
  reality: {backend: bullet, set: {sensors.source: live, camera.renderer: osmesa}}
trials:
  repeats: 3
  seed: 2026
metrics: [fitness, success, steps_to_score]
bootstrap: 2000
