# Spiralling ablation, start_80mm: the starts 80 mm centre to centre (19 mm gap; shipped 63 mm, 2 mm gap), same bearings and headings, ball on the centre spot.
# Evaluations to the first spiraller (the first generation whose best has a training fitness
# >= 100, read from stats.csv by tools/spiral_ablation.py) at the shipped GP setting (4 islands of 400 on 20x20 cellular grids,
# tournament 4, migration 2 every 10; budget 5 generations),
# seeds 1-8, each run stopped there (stop_at_fitness: 100); then the best-of-run on 60 held-out
# trials (6 starts x 10 repeats) in the same world.
# Run by: tools/spiral_ablation.py (docs/results/spiralling-search/README.md).
config: configs/ball_spiralling.yaml
evolve:
  - {name: shipped, config: configs/ball_spiralling.yaml, seed_range: [1, 8], set: {trials.starts: '[{x_m: 0.3200, y_m: 0.3500, heading_deg: 0}, {x_m: 0.4000, y_m: 0.4300, heading_deg: -120}, {x_m: 0.4000, y_m: 0.2700, heading_deg: 120}, {x_m: 0.4800, y_m: 0.3500, heading_deg: 180}, {x_m: 0.3434, y_m: 0.4066, heading_deg: -105}, {x_m: 0.4566, y_m: 0.2934, heading_deg: -165}]', gp.generations: 5, stop_at_fitness: 100}}
conditions:
  held_out: {backend: lut, set: {trials.starts: '[{x_m: 0.3200, y_m: 0.3500, heading_deg: 0}, {x_m: 0.4000, y_m: 0.4300, heading_deg: -120}, {x_m: 0.4000, y_m: 0.2700, heading_deg: 120}, {x_m: 0.4800, y_m: 0.3500, heading_deg: 180}, {x_m: 0.3434, y_m: 0.4066, heading_deg: -105}, {x_m: 0.4566, y_m: 0.2934, heading_deg: -165}]'}}
trials: {repeats: 10, seed: 2026}
metrics: [fitness, success]
bootstrap: 1000
