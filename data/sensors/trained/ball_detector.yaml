# evoball trained virtual sensor (format: docs/vision.md)
format: evoball-sensor
version: 1
name: ball_detector
sensor: ball_detector
intensity_scale: 0.12156862745098039
language: {pixels: 32, with_minmax: true, with_edge1: false, with_edge2: false, minmax_index: false, pixel_terminals: false, constant_lo: 0, constant_hi: 0}
provenance:
  dataset: "/tmp/vision/d1"
  dataset_hash: "178e36f48e080949"
  train_split: "train"
  validation_split: "validation"
  seed: 5
  generation: 26
  generations_run: 41
  train_fitness: 0.929
  validation_fitness: 0.929
  anomalous_removed: 0
  config: "configs/sensors/ball_detector.yaml"
  generator: "evoball 0.1.0 (d915edadcf14-dirty)"
tree: "(% (IFLTE (IFLTE (+ MAX 13.888183154331303) (IFLTE MAX (% (+ (PIXEL MAX) MIN) MIN) 21.77135628476511 (- MIN 22.453446932677068)) (- (% 30.783763336752504 MIN) (% MIN MAX)) (IFLTE MAX (* MIN 8.011651514030854) 2.533818825142437 (+ (- (PIXEL MIN) (- MIN MAX)) 27.07917303912027))) (* (- (+ MAX 13.888183154331303) (+ 30.25483767582515 MIN)) (- (+ MIN MIN) (+ 6.8648769322418115 2.4176179566900453))) (% (- (+ MAX 13.888183154331303) (+ 30.25483767582515 MIN)) MAX) (- (- (+ (- (+ MAX MAX) (- MIN MAX)) 27.07917303912027) (* MIN 8.011651514030854)) (% (PIXEL (+ MAX 30.50210156784629)) (IFLTE (+ (IFLTE MIN MAX 8.131575152130196 MAX) (IFLTE MAX MAX MAX 13.188628986504229)) MAX MAX 6.668884752297112)))) (% MAX MAX))"
