# Spiralling ablation, combined_minus_ir_ball_28mm: the five suspects together except ir_ball_28mm (at its shipped value).
# Evaluations to the first spiraller (the first generation whose best has a training fitness
# >= 100, read from stats.csv by tools/spiral_ablation.py) at the thesis's GP setting (population 40 on a 4x1 cellular grid, tournament 2,
# one island; budget 100 generations),
# seeds 1-8, each run to the end of its budget; then every best-of-run on 60 held-out
# trials (6 starts x 10 repeats) in the same world.
# Run by: tools/spiral_ablation.py (docs/results/spiralling-search/README.md).
config: configs/ball_spiralling.yaml
evolve:
  - {name: thesis, config: configs/ball_spiralling.yaml, seed_range: [1, 8], set: {lut.impossiball.speed_factor_max: 1.0, trials.starts: '[{x_m: 0.3200, y_m: 0.3500, heading_deg: 0}, {x_m: 0.4000, y_m: 0.4300, heading_deg: -120}, {x_m: 0.4000, y_m: 0.2700, heading_deg: 120}, {x_m: 0.4800, y_m: 0.3500, heading_deg: 180}, {x_m: 0.3434, y_m: 0.4066, heading_deg: -105}, {x_m: 0.4566, y_m: 0.2934, heading_deg: -165}]', fitness.visit_max_distance_m: 0, fitness.sectors: 4, gp.population: 40, gp.cellular.width: 4, gp.cellular.height: 1, gp.tournament: 2, gp.islands.count: 1, gp.generations: 100}}
conditions:
  held_out: {backend: lut, set: {lut.impossiball.speed_factor_max: 1.0, trials.starts: '[{x_m: 0.3200, y_m: 0.3500, heading_deg: 0}, {x_m: 0.4000, y_m: 0.4300, heading_deg: -120}, {x_m: 0.4000, y_m: 0.2700, heading_deg: 120}, {x_m: 0.4800, y_m: 0.3500, heading_deg: 180}, {x_m: 0.3434, y_m: 0.4066, heading_deg: -105}, {x_m: 0.4566, y_m: 0.2934, heading_deg: -165}]', fitness.visit_max_distance_m: 0, fitness.sectors: 4}}
trials: {repeats: 10, seed: 2026}
metrics: [fitness, success]
bootstrap: 1000
