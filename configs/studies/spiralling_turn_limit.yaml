# Thesis 8.7's proposed fix, first step: ball spiralling re-evolved with "an additional
# constraint on the rotational velocity" (world.robot.max_turn_dps: a command turning faster
# than the limit is replaced by the nearest one within it, in lut and bullet alike; docs/world.md).
# The limit, 45 degrees/s, comes from docs/results/blur-dose-response/ by the rule stated
# there. The shipped config (configs/ball_spiralling.yaml: 4 islands of 400, 100 generations),
# seeds 1-8, into DIR/runs/spiral_limited/; the study then re-tests those best-of-runs and the
# current unlimited primitive (configs/primitives/spiralling_s6.txt) on held-out trials in lut
# with and without the limit. Results: docs/results/blur-turn-limit/ (command there).
config: configs/ball_spiralling.yaml
controllers:
  - configs/primitives/spiralling_s6.txt
evolve:
  - {name: spiral_limited, config: configs/ball_spiralling.yaml, seed_range: [1, 8],
    set: {world.robot.max_turn_dps: 45}}
conditions:
  limited: {backend: lut, set: {world.robot.max_turn_dps: 45}}
  free: {backend: lut}
trials: {repeats: 10, seed: 8071}
metrics: [fitness, success, turn_rate_dps, spins_per_revolution, steps_per_revolution]
bootstrap: 2000
