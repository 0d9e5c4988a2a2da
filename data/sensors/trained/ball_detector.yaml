# evoball trained virtual sensor (format: docs/vision.md)
format: evoball-sensor
version: 1
name: ball_detector
sensor: ball_detector
intensity_scale: 0.12156862745098039
language: {pixels: 32, with_minmax: true, with_edge1: false, with_edge2: false, minmax_index: false, pixel_terminals: false, constant_lo: 0, constant_hi: 0}
provenance:
  dataset: "/tmp/vision/d5"
  dataset_hash: "34fd2c1fec6c0310"
  train_split: "train"
  validation_split: "validation"
  seed: 1
  generation: 15
  generations_run: 30
  train_fitness: 0.933
  validation_fitness: 0.928
  anomalous_removed: 0
  config: "configs/sensors/ball_detector.yaml"
  generator: "evoball 0.1.0 (397b74541fe4-dirty)"
tree: "(* (* MAX MIN) (+ (* (% (- MAX 20.620375119344978) MAX) (IFLTE (% 30.80049204624299 MIN) (IFLTE (% MAX MAX) (+ 1.7446653566192531 MAX) 3.5640105496541934 MIN) (IFLTE (- 7.7453359760143385 (IFLTE MAX 19.36821682973725 MAX MIN)) (IFLTE (% MAX MIN) (IFLTE MAX MIN 3.539932877319432 MIN) (IFLTE MAX MIN 3.539932877319432 MIN) (PIXEL MAX)) (+ (+ MIN MAX) (+ MIN MAX)) (IFLTE (% MIN MIN) (+ 22.882939523160758 MAX) (+ 0.5652927132727557 27.546569859819453) MAX)) (+ 11.021767962478522 MIN))) (IFLTE (- (* 20.547630628648317 MIN) (+ 22.882939523160758 MAX)) (IFLTE (% (+ (+ MAX 18.223310891779562) 14.988227096479937) MIN) (IFLTE MAX (PIXEL 14.000283466803602) (* MIN 16.165181614236463) MAX) (+ (* (* MIN 16.165181614236463) 16.233551053992606) 19.36821682973725) MIN) (+ (- MIN 6.009607610223792) (+ MIN MAX)) (IFLTE (% MIN MIN) (* 20.620375119344978 (* 17.466534523474934 26.06901064073632)) (% (- MAX 20.620375119344978) (- MIN MIN)) (% 30.80049204624299 MIN)))))"
