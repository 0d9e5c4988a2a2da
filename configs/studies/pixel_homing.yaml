# Pixel-level homing controllers (docs/results/pixel-vs-virtual): the eight best-of-runs of
# configs/pixel/ball_homing.yaml, evolved by this study (`evolve:`, in lut with the ray-cast camera
# every step, seeds 1-8; docs/results/pixel-vs-virtual/run.sh copies them into controllers/),
# on fresh trials in lut, and carried to bullet with the OSMesa camera (the reference renderer)
# and motion blur over bullet's substeps; trial seeds held out from every evolution and selection.
config: configs/pixel/ball_homing.yaml
evolve:
  - {name: homing-pixel, config: configs/pixel/ball_homing.yaml, seed_range: [1, 8]}
conditions:
  sim: {backend: lut}
  reality: {backend: bullet, set: {camera.renderer: osmesa}}
trials:
  repeats: 3
  seed: 2026
metrics: [fitness, success, steps_to_ball]
bootstrap: 2000
