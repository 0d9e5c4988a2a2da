# evoball trained virtual sensor (format: docs/vision.md)
format: evoball-sensor
version: 1
name: ball_position
sensor: ball_position
intensity_scale: 0.12156862745098039
language: {pixels: 32, with_minmax: true, with_edge1: true, with_edge2: false, minmax_index: false, pixel_terminals: false, constant_lo: 0, constant_hi: 0}
position: {edges: [0.010505390353500843, 0.04007958993315697, 0.048253756016492844, 0.13403677940368652], values: [0.055048388653683306, 0.33361384913228187, 0.5362964552978924, 0.7915251352689533, 0.9002336206103778]}
provenance:
  dataset: "/tmp/vision/ds1"
  dataset_hash: "804aa40a0a4a7c2d"
  train_split: "train"
  validation_split: "validation"
  seed: 1
  generation: 46
  generations_run: 50
  train_fitness: 0.9048668890848
  validation_fitness: 0.8467714906049403
  anomalous_removed: 0
  config: "configs/sensors/ball_position.yaml"
  generator: "evoball 0.1.0 (611ba4e5f1e1-dirty)"
tree: "(% (PIXEL (% (% MIN 8.565892213485965) (% MAX (* (* 3.5261986124833387 MAX) (+ MIN 5.77384238989666))))) (* (* 24.441395419579788 (IFLTE (- (PIXEL (% MIN 18.27138713403912)) 6.957792642801832) (% (* MAX (- MAX MIN)) 26.06901064073632) (% (PIXEL MIN) (PIXEL (* 5.44166740487262 MIN))) (* 5.44166740487262 MIN))) (PIXEL (% (* (PIXEL (+ MIN 5.77384238989666)) (% (+ MAX 17.11823507781081) 17.11823507781081)) 22.7220725042222))))"
