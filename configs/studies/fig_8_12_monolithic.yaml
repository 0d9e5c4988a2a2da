# Figure 8.12 the thesis's way (8.7), the monolithic side: the study evolves
# configs/push_to_goal_monolithic.yaml (one primitive over the IRs and the goal detector) at both
# GP sizes, seeds 1-10: `mono-400x100` is the shipped config (population 400, 100 steady-state
# generations, cellular 8 x 5 = 10 per cell, max_depth_crossover 10; thesis 8.7) and `mono-40x40`
# the hierarchy's size (population 40, 40 generations, cellular 4 x 1 = 10 per cell, the
# hierarchy's grid; max_depth_crossover stays at the shipped 10, the hierarchy has 8). The
# `-gen0` blocks are the same runs stopped after the initial population (gp.generations 0):
# their best-of-runs are the initial populations' best. Every best-of-run is re-tested on fresh
# trials in lut and in bullet with live sensors and the OSMesa camera, on the same trial seeds as
# fig_8_12_hierarchical.yaml (the same study seed and starts). Results and command:
# docs/results/fig-8-12/.
config: configs/push_to_goal_monolithic.yaml
evolve:
  - name: mono-40x40
    config: configs/push_to_goal_monolithic.yaml
    seed_range: [1, 10]
    set: {gp.population: 40, gp.generations: 40, gp.cellular.width: 4, gp.cellular.height: 1}
  - {name: mono-400x100, config: configs/push_to_goal_monolithic.yaml, seed_range: [1, 10]}
  - name: mono-40x40-gen0
    config: configs/push_to_goal_monolithic.yaml
    seed_range: [1, 10]
    set: {gp.population: 40, gp.generations: 0, gp.cellular.width: 4, gp.cellular.height: 1}
  - {name: mono-400x100-gen0, config: configs/push_to_goal_monolithic.yaml, seed_range: [1, 10],
    set: {gp.generations: 0}}
conditions:
  sim: {backend: lut}
  reality: {backend: bullet, set: {sensors.source: live, camera.renderer: osmesa}}
trials:
  repeats: 10
  seed: 8120
metrics: [fitness, success, steps_to_score]
bootstrap: 2000
