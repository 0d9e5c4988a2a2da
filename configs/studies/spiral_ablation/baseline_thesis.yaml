# Spiralling ablation, baseline: the shipped world: impossiball (speed factor 0.5-3), starts 63 mm centre to centre (2 mm gap), IR ball table to 38 mm, proximity rule 12 cm, 8 sectors.
# Evaluations to the first spiraller (the first generation whose best has a training fitness
# >= 100, read from stats.csv by tools/spiral_ablation.py) at the thesis's GP setting (population 40 on a 4x1 cellular grid, tournament 2,
# one island; budget 100 generations),
# seeds 1-8, each run to the end of its budget; then every best-of-run on 60 held-out
# trials (6 starts x 10 repeats) in the same world.
# Run by: tools/spiral_ablation.py (docs/results/spiralling-search/README.md).
config: configs/ball_spiralling.yaml
evolve:
  - {name: thesis, config: configs/ball_spiralling.yaml, seed_range: [1, 8], set: {gp.population: 40, gp.cellular.width: 4, gp.cellular.height: 1, gp.tournament: 2, gp.islands.count: 1, gp.generations: 100}}
conditions:
  held_out: {backend: lut}
trials: {repeats: 10, seed: 2026}
metrics: [fitness, success]
bootstrap: 1000
