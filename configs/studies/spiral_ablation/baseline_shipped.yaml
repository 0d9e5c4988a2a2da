# Spiralling ablation, baseline: the shipped world: impossiball (speed factor 0.5-3), starts 63 mm centre to centre (2 mm gap), IR ball table to 38 mm, proximity rule 12 cm, 8 sectors.
# Evaluations to the first spiraller (the first generation whose best has a training fitness
# >= 100, read from stats.csv by tools/spiral_ablation.py) at the shipped GP setting (4 islands of 400 on 20x20 cellular grids,
# tournament 4, migration 2 every 10; budget 5 generations),
# seeds 1-8, each run stopped there (stop_at_fitness: 100); then the best-of-run on 60 held-out
# trials (6 starts x 10 repeats) in the same world.
# Run by: tools/spiral_ablation.py (docs/results/spiralling-search/README.md).
config: configs/ball_spiralling.yaml
evolve:
  - {name: shipped, config: configs/ball_spiralling.yaml, seed_range: [1, 8], set: {gp.generations: 5, stop_at_fitness: 100}}
conditions:
  held_out: {backend: lut}
trials: {repeats: 10, seed: 2026}
metrics: [fitness, success]
bootstrap: 1000
