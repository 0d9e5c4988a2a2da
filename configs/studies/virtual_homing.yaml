# Virtual-sensor homing controllers, the other side of docs/results/pixel-vs-virtual: the eight
# best-of-runs of configs/ball_homing.yaml, evolved by this study (`evolve:`, in lut on the
# characterised ball detector, seeds 1-8, the same GP budget as the pixel runs) on fresh trials
# in lut, and carried to bullet with live sensors (the OSMesa camera with motion blur, the trained sensors on its frames).
config: configs/ball_homing.yaml
evolve:
  - {name: homing-lee, config: configs/ball_homing.yaml, seed_range: [1, 8]}
conditions:
  sim: {backend: lut}
  reality: {backend: bullet, set: {sensors.source: live, camera.renderer: osmesa}}
trials:
  repeats: 3
  seed: 2026
metrics: [fitness, success, steps_to_ball]
bootstrap: 2000
