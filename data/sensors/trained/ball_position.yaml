# evoball trained virtual sensor (format: docs/vision.md)
format: evoball-sensor
version: 1
name: ball_position
sensor: ball_position
intensity_scale: 0.12156862745098039
language: {pixels: 32, with_minmax: true, with_edge1: true, with_edge2: false, minmax_index: false, pixel_terminals: false, constant_lo: 0, constant_hi: 0}
position: {edges: [0.3731114864349365, 1.0434319972991943, 1.5049445629119873, 3.2870264053344727], values: [0.07476707029916192, 0.30886036072886064, 0.5187959431827601, 0.7962958108694195, 0.917998263882987]}
provenance:
  dataset: "/tmp/vision/d5"
  dataset_hash: "34fd2c1fec6c0310"
  train_split: "train"
  validation_split: "validation"
  seed: 2
  generation: 39
  generations_run: 50
  train_fitness: 0.9081520970571731
  validation_fitness: 0.8452313183905441
  anomalous_removed: 0
  config: "configs/sensors/ball_position.yaml"
  generator: "evoball 0.1.0 (397b74541fe4-dirty)"
tree: "(* (% (PIXEL 23.848689041835442) MAX) (- (+ (PIXEL (* MAX 30.247302455650022)) (% MAX (PIXEL (PIXEL 23.848689041835442)))) (PIXEL (IFLTE (IFLTE MAX (EDGE1 (- 10.902782366540986 MAX)) 15.31411375792569 (+ (% MAX MAX) (PIXEL MIN))) (PIXEL (PIXEL (+ MIN 7.371390356354276))) 26.596262422403278 (EDGE1 (+ MAX 9.131287418909125))))))"
