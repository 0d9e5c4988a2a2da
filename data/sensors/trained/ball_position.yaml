# evoball trained virtual sensor (format: docs/vision.md)
format: evoball-sensor
version: 1
name: ball_position
sensor: ball_position
intensity_scale: 0.12156862745098039
language: {pixels: 32, with_minmax: true, with_edge1: true, with_edge2: false, minmax_index: false, pixel_terminals: false, constant_lo: 0, constant_hi: 0}
position: {edges: [0.6805603802204132, 2.1317763328552246, 2.905961275100708, 4.87559700012207], values: [0.08617461970730256, 0.30369174120424325, 0.5727935962419118, 0.7284940402876857, 0.9255634515220454]}
provenance:
  dataset: "/tmp/vision/d1"
  dataset_hash: "178e36f48e080949"
  train_split: "train"
  validation_split: "validation"
  seed: 5
  generation: 8
  generations_run: 23
  train_fitness: 0.8660966703989798
  validation_fitness: 0.8410012246204251
  anomalous_removed: 0
  config: "configs/sensors/ball_position.yaml"
  generator: "evoball 0.1.0 (d915edadcf14-dirty)"
tree: "(- (% (+ (- (EDGE1 (EDGE1 MAX)) 12.499246654133533) (+ 18.50803809849388 (+ (PIXEL 24.178444411815843) (% (PIXEL 26.34269508820827) (* MAX 24.178444411815843))))) (+ (PIXEL MIN) (% (PIXEL 26.34269508820827) (* MAX 27.304301224436117)))) (- (PIXEL (- (% MIN MAX) (% 22.382742531205434 (% (+ MIN MAX) (% MAX MAX))))) (PIXEL (+ (* 27.082098420869748 (IFLTE 3.014411951930632 (% MAX MAX) 29.543744368312986 18.50803809849388)) MAX))))"
