# Spiralling ablation, sectors_4: 4 sectors instead of 8 (the thesis does not give S).
# Evaluations to the first spiraller (the first generation whose best has a training fitness
# >= 100, read from stats.csv by tools/spiral_ablation.py) at the thesis's GP setting (population 40 on a 4x1 cellular grid, tournament 2,
# one island; budget 100 generations),
# seeds 1-8, each run to the end of its budget; then every best-of-run on 60 held-out
# trials (6 starts x 10 repeats) in the same world.
# Run by: tools/spiral_ablation.py (docs/results/spiralling-search/README.md).
config: configs/ball_spiralling.yaml
evolve:
  - {name: thesis, config: configs/ball_spiralling.yaml, seed_range: [1, 8], set: {fitness.sectors: 4, gp.population: 40, gp.cellular.width: 4, gp.cellular.height: 1, gp.tournament: 2, gp.islands.count: 1, gp.generations: 100}}
conditions:
  held_out: {backend: lut, set: {fitness.sectors: 4}}
trials: {repeats: 10, seed: 2026}
metrics: [fitness, success]
bootstrap: 1000
