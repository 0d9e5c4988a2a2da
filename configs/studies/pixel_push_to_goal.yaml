# Pixel-level monolithic push-to-goal (docs/results/pixel-vs-virtual, "Push-to-goal"): the study
# evolves configs/pixel/push_to_goal.yaml (GE comparisons over the IRs, constants and image
# sub-trees on the 32-pixel frame the ray-cast camera renders every control step) in lut for seeds
# 1-8, at a quarter of the config's budget (population 400, 25 steady-state generations: 10,400
# evaluations of 6 trials; the shipped 100 generations did not fit the session's CPU time on the
# shared machine), then runs the eight best-of-runs on fresh trials in lut and carries them to
# bullet with the OSMesa camera (the reference renderer) and motion blur over bullet's substeps.
# virtual_push_to_goal.yaml is the other side, at the same budget.
config: configs/pixel/push_to_goal.yaml
evolve:
  - {name: pixel, config: configs/pixel/push_to_goal.yaml, seed_range: [1, 8], set: {gp.generations: 25}}
conditions:
  sim: {backend: lut}
  reality: {backend: bullet, set: {camera.renderer: osmesa}}
trials:
  repeats: 3
  seed: 2026
metrics: [fitness, success, steps_to_score]
bootstrap: 2000
