# Figure 8.12 the thesis's way (8.7), the hierarchical side: the study evolves the arbitrator of
# configs/push_to_goal_hierarchical.yaml (over configs/primitives/pushing_s4.txt and
# spiralling_s6.txt) at both GP sizes, seeds 1-10: `hier-40x40` is the shipped config (population
# 40, 40 steady-state generations, cellular 4 x 1 = 10 per cell; thesis 8.6) and `hier-400x100`
# the monolithic's size (population 400, 100 generations, cellular 8 x 5 = 10 per cell, the
# monolithic's grid; max_depth_crossover stays at the shipped 8, the monolithic has 10). The
# `-gen0` blocks are the same runs stopped after the initial population (gp.generations 0, the
# same seeds draw the same generation 0): their best-of-runs are the initial populations' best,
# to test on fresh trials whether the hierarchy "has already converged in the initial
# population". Every best-of-run is re-tested on fresh trials in lut and in bullet with live
# sensors and the OSMesa camera; fig_8_12_monolithic.yaml is the other side, on the same trial
# seeds. Results and command: docs/results/fig-8-12/.
config: configs/push_to_goal_hierarchical.yaml
evolve:
  - {name: hier-40x40, config: configs/push_to_goal_hierarchical.yaml, seed_range: [1, 10]}
  - name: hier-400x100
    config: configs/push_to_goal_hierarchical.yaml
    seed_range: [1, 10]
    set: {gp.population: 400, gp.generations: 100, gp.cellular.width: 8, gp.cellular.height: 5}
  - {name: hier-40x40-gen0, config: configs/push_to_goal_hierarchical.yaml, seed_range: [1, 10],
    set: {gp.generations: 0}}
  - name: hier-400x100-gen0
    config: configs/push_to_goal_hierarchical.yaml
    seed_range: [1, 10]
    set: {gp.population: 400, gp.generations: 0, gp.cellular.width: 8, gp.cellular.height: 5}
conditions:
  sim: {backend: lut}
  reality: {backend: bullet, set: {sensors.source: live, camera.renderer: osmesa}}
trials:
  repeats: 10
  seed: 8120
metrics: [fitness, success, steps_to_score]
bootstrap: 2000
