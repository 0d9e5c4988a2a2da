# evoball trained virtual sensor (format: docs/vision.md)
format: evoball-sensor
version: 1
name: goal_detector
sensor: goal_detector
intensity_scale: 0.12156862745098039
language: {pixels: 32, with_minmax: true, with_edge1: true, with_edge2: false, minmax_index: false, pixel_terminals: false, constant_lo: 0, constant_hi: 0}
provenance:
  dataset: "/tmp/gap/ds-spin"
  dataset_hash: "d4c474b547d50ea0"
  train_split: "goal_train"
  validation_split: "goal_validation"
  seed: 2
  generation: 23
  generations_run: 38
  train_fitness: 0.937
  validation_fitness: 0.934
  anomalous_removed: 0
  config: "configs/sensors/goal_detector.yaml"
  generator: "evoball 0.1.0 (687efb1cae65-dirty)"
tree: "(* (IFLTE (IFLTE (+ MIN MAX) (PIXEL MAX) (* (IFLTE 5.2981055711353795 MIN 28.358584494544814 MAX) (% MAX (EDGE1 (PIXEL 1.7747192390686384)))) (* (* 10.120371321663104 MIN) (% MAX 19.123177453831822))) (- (IFLTE (IFLTE (+ MAX 23.30918622490459) (* 0.8309237469847415 MIN) 1.6889699411617134 (IFLTE MIN MIN (EDGE1 (IFLTE MIN 8.460984679506751 8.203514727740645 16.57940524686285)) MIN)) (- 6.743841631460151 (IFLTE 5.812960051581872 MIN MAX 4.228670014592076)) MAX (% MAX MAX)) (* MAX MIN)) (% (PIXEL (* 27.209680173664786 MIN)) MAX) (+ MIN (+ MAX (PIXEL (+ (PIXEL (EDGE1 21.634065469891485)) (+ MAX (% MAX MIN))))))) (- (* (IFLTE (IFLTE (- 1.6889699411617134 MIN) (PIXEL 25.21398813814682) MIN (% MIN 10.32738613884035)) (* (% MAX 22.842324238040298) (- (+ MAX (- MAX (IFLTE 15.71766483527152 MIN MIN MIN))) MIN)) (% (+ MIN (IFLTE 21.165576002364812 MAX (% MAX MIN) (* MIN MAX))) (IFLTE 3.5431953716565117 18.304767123139627 27.333190213245057 12.016142957168276)) (+ (PIXEL (IFLTE 6.765501412337787 18.304767123139627 27.333190213245057 12.016142957168276)) (+ MAX (PIXEL (* 10.120371321663104 MIN))))) (- (+ MAX (+ MAX 10.120371321663104)) (* (* 10.120371321663104 MIN) (% MAX 19.123177453831822)))) (* (IFLTE 5.2981055711353795 MIN 28.358584494544814 MAX) (% MAX 19.123177453831822))))"
