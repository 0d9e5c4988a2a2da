# evoball trained virtual sensor (format: docs/vision.md)
format: evoball-sensor
version: 1
name: ball_detector
sensor: ball_detector
intensity_scale: 0.12156862745098039
language: {pixels: 32, with_minmax: true, with_edge1: true, with_edge2: false, minmax_index: false, pixel_terminals: false, constant_lo: 0, constant_hi: 0}
provenance:
  dataset: "/tmp/vision/ds1"
  dataset_hash: "804aa40a0a4a7c2d"
  train_split: "train"
  validation_split: "validation"
  seed: 1
  generation: 47
  generations_run: 50
  train_fitness: 0.935
  validation_fitness: 0.933
  anomalous_removed: 0
  config: "configs/sensors/ball_detector.yaml"
  generator: "evoball 0.1.0 (611ba4e5f1e1-dirty)"
tree: "(+ (* (IFLTE (IFLTE 3.5261986124833387 3.5261986124833387 2.7400182374752555 MIN) (* (% 0.3586185943410014 MIN) MAX) (% (- 15.533972409286209 MIN) MAX) (+ (IFLTE MIN (+ (- MAX 23.427862863413548) (EDGE1 29.789199252733923)) 19.924692034951672 18.954767233946896) (+ MIN (+ MIN MAX)))) (+ (* (IFLTE MIN 3.5261986124833387 2.7400182374752555 13.56570338061896) (% MAX 10.727159882194576)) (- MAX (+ 18.003791191338827 MIN)))) (IFLTE MIN (- (* (IFLTE MIN 3.5261986124833387 2.7400182374752555 13.56570338061896) (% MAX 10.727159882194576)) MIN) 6.043531171577348 (* (IFLTE 15.533972409286209 (* (% 0.3586185943410014 MIN) MAX) MIN (- MAX (+ 18.003791191338827 MIN))) (+ (* (IFLTE (IFLTE MIN MIN 6.159227010317442 4.092759514079054) 3.5261986124833387 2.7400182374752555 13.56570338061896) (% MAX 10.727159882194576)) (PIXEL MIN)))))"
