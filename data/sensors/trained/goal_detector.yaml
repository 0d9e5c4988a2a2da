# evoball trained virtual sensor (format: docs/vision.md)
format: evoball-sensor
version: 1
name: goal_detector
sensor: goal_detector
intensity_scale: 0.12156862745098039
language: {pixels: 32, with_minmax: true, with_edge1: true, with_edge2: false, minmax_index: false, pixel_terminals: false, constant_lo: 0, constant_hi: 0}
provenance:
  dataset: "/tmp/vision/d5"
  dataset_hash: "34fd2c1fec6c0310"
  train_split: "goal_train"
  validation_split: "goal_validation"
  seed: 1
  generation: 0
  generations_run: 15
  train_fitness: 0.981
  validation_fitness: 0.972
  anomalous_removed: 0
  config: "configs/sensors/goal_detector.yaml"
  generator: "evoball 0.1.0 (397b74541fe4-dirty)"
tree: "(- 4.825767088484632 MIN)"
