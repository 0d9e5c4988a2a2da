# evoball trained virtual sensor (format: docs/vision.md)
format: evoball-sensor
version: 1
name: goal_detector
sensor: goal_detector
intensity_scale: 0.12156862745098039
language: {pixels: 32, with_minmax: true, with_edge1: true, with_edge2: false, minmax_index: false, pixel_terminals: false, constant_lo: 0, constant_hi: 0}
provenance:
  dataset: "/tmp/vision/ds1"
  dataset_hash: "804aa40a0a4a7c2d"
  train_split: "goal_train"
  validation_split: "goal_validation"
  seed: 1
  generation: 6
  generations_run: 21
  train_fitness: 0.982
  validation_fitness: 0.974
  anomalous_removed: 0
  config: "configs/sensors/goal_detector.yaml"
  generator: "evoball 0.1.0 (611ba4e5f1e1-dirty)"
tree: "(% (+ (PIXEL (% (- (% (+ (PIXEL (% (+ (IFLTE (EDGE1 12.215432542045507) (+ MIN MIN) MIN (PIXEL MIN)) (- 26.442761178327476 (+ 30.121375037282114 3.5261986124833387))) (% MAX 21.37715302621963))) (- 26.442761178327476 (+ (* MIN MIN) MAX))) (% (IFLTE MIN 30.351629521710564 MAX MIN) (IFLTE MAX MAX MAX (% (PIXEL MIN) (+ 14.479664014996052 MAX))))) (IFLTE MIN 3.809541092152279 MIN 24.155892366589686)) (% MAX 21.37715302621963))) (- 26.442761178327476 (+ (* MIN MIN) (* (% MAX (IFLTE (% 8.37207017616632 MAX) MIN MIN MAX)) MIN)))) (% (IFLTE MAX 30.351629521710564 MAX MIN) (* 3.798960609752046 MIN)))"
