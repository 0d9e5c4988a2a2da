# virtual-sensor table (docs/formats.md); written by evoball
sensor: ball_detector
provenance: "evoball sensor characterise: sensor ball_detector (data/sensors/trained/ball_detector.yaml), dataset /tmp/vision/d1 (hash 178e36f48e080949), split test, 11600 images, one-way ANOVA per factor within each class at p = 0.01"
classes:
  - class: "ball:none goal:none overlap:none"
    p_correct: [0.9954166666666666]
  - class: "ball:none goal:whole overlap:none"
    p_correct: [0.9940119760479041]
  - class: "ball:none goal:cut_left overlap:none"
    p_correct: [0.9931176875430144]
  - class: "ball:none goal:cut_right overlap:none"
    axes:
      - {factor: goal_width_deg, edges: [0.01855521812431249, 5.718104280416847, 11.836336884622995, 18, 24.83893666887857, 35.853804595790635]}
    p_correct: [0.9479553903345725, 0.9925925925925926, 1, 0.989010989010989, 0.9925925925925926]
  - class: "ball:none goal:cut_both overlap:none"
    p_correct: [0.9956896551724138]
  - class: "ball:whole goal:none overlap:none"
    axes:
      - {factor: ball_distance_m, edges: [0.06627487876971815, 0.16333269912839338, 0.23932486793451188, 0.350898052144648, 0.4217916376068994, 0.5859305531180405]}
    p_correct: [0.9340974212034384, 0.9914040114613181, 0.997134670487106, 0.997134670487106, 0.997134670487106]
  - class: "ball:whole goal:whole overlap:none"
    p_correct: [0.8275]
  - class: "ball:whole goal:whole overlap:goal_left"
    axes:
      - {factor: ball_distance_m, edges: [0.06824718968533283, 0.17517611963168916, 0.2665080336444347, 0.5833443671872589]}
      - {factor: goal_width_deg, edges: [20.448057412525472, 22.262385719507712, 25.289730973999276, 31.307514667327524]}
    p_correct: [0, 0.8, 0.7647058823529411, 0.8, 0.7647058823529411, 0.7647058823529411, 0.7647058823529411, 0.7647058823529411, 1]
  - class: "ball:whole goal:whole overlap:goal_right"
    p_correct: [0.96875]
  - class: "ball:whole goal:whole overlap:inside"
    p_correct: [0.9622641509433962]
  - class: "ball:whole goal:whole overlap:covering"
    p_correct: [0.8275]
  - class: "ball:whole goal:cut_left overlap:none"
    axes:
      - {factor: ball_visible_fraction, edges: [0.037585562265343556, 0.08743128902587509, 0.1260416219745603, 0.1676416283927319, 0.22051771909132561, 0.346561489797463]}
      - {factor: goal_angle_deg, edges: [6.001940592525647, 17.62790690891896, 22.240322554168323, 26.322592347136997, 30.227793524728547, 44.8314340577225]}
    p_correct: [0.879746835443038, 0.879746835443038, 0.8333333333333334, 0.5, 0.4117647058823529, 0.879746835443038, 1, 1, 1, 0.75, 1, 1, 1, 1, 0.8333333333333334, 1, 1, 1, 1, 0.879746835443038, 0.9285714285714286, 1, 1, 0.8, 0.879746835443038]
  - class: "ball:whole goal:cut_left overlap:goal_right"
    p_correct: [0.9736842105263158]
  - class: "ball:whole goal:cut_left overlap:inside"
    p_correct: [0.9943502824858758]
  - class: "ball:whole goal:cut_right overlap:none"
    axes:
      - {factor: ball_distance_m, edges: [0.06631382690552133, 0.14631602718817005, 0.28671776012549577, 0.3297034255169714, 0.37296844489360326, 0.4529716876283434]}
    p_correct: [0.5238095238095238, 1, 0.9090909090909091, 1, 1]
  - class: "ball:whole goal:cut_right overlap:goal_left"
    p_correct: [0.9625668449197861]
  - class: "ball:whole goal:cut_right overlap:inside"
    p_correct: [0.9863636363636363]
  - class: "ball:whole goal:cut_both overlap:inside"
    p_correct: [1]
  - class: "ball:cut_left goal:none overlap:none"
    axes:
      - {factor: ball_width_deg, edges: [0.006184814010367745, 2.49896787705015, 5.089475013632606, 7.576055271279612, 10.565701877898956, 17.7544082032554]}
    p_correct: [0.08152173913043478, 0.8043478260869565, 0.967391304347826, 0.9836956521739131, 0.9675675675675676]
  - class: "ball:cut_left goal:whole overlap:none"
    p_correct: [0.5555555555555556]
  - class: "ball:cut_left goal:whole overlap:goal_left"
    p_correct: [0.8333333333333334]
  - class: "ball:cut_left goal:whole overlap:covering"
    p_correct: [0.8275]
  - class: "ball:cut_left goal:cut_left overlap:inside"
    axes:
      - {factor: ball_angle_deg, edges: [10.090797697050217, 14.66364955457062, 17.089043611964456, 19.418060192628914, 21.593647526384075, 26.57490314559458]}
      - {factor: goal_width_deg, edges: [1.9828893659020288, 11.600730516453812, 15.934039188743974, 19.976270698266323, 25.16154638709179, 35.52066725243083]}
    p_correct: [0.6617647058823529, 1, 0.9375, 0.9047619047619048, 1, 0.875, 1, 0.8235294117647058, 1, 1, 0.9166666666666666, 0.8666666666666667, 0.9333333333333333, 1, 1, 0.4117647058823529, 0.5, 0.4166666666666667, 0.4, 0.6153846153846154, 0, 0, 0, 0, 0]
  - class: "ball:cut_left goal:cut_left overlap:covering"
    axes:
      - {factor: ball_angle_deg, edges: [11.927463284390567, 14.63948836197179, 16.846659516193554, 19.205617660641636, 23.497483678652042]}
    p_correct: [1, 0.9090909090909091, 1, 0.3333333333333333]
  - class: "ball:cut_left goal:cut_right overlap:none"
    axes:
      - {factor: ball_angle_deg, edges: [10.096970001701758, 14.613612889585676, 17.077166237548063, 19.596318178102024, 21.941389015703372, 26.424557786178493]}
      - {factor: ball_visible_fraction, edges: [0.014277712757748431, 0.06862039372433015, 0.09128189856797511, 0.1546448730264344, 0.32397699020514803, 0.42351723839911476]}
    p_correct: [0.16666666666666666, 1, 1, 0.5401459854014599, 0.5401459854014599, 0.2, 1, 1, 0.8333333333333334, 1, 0.5401459854014599, 0.8, 0.8333333333333334, 1, 1, 0.5401459854014599, 0.5401459854014599, 0, 0.25, 0.5, 0, 0, 0, 0.5401459854014599, 0.5401459854014599]
  - class: "ball:cut_left goal:cut_right overlap:goal_left"
    p_correct: [1]
  - class: "ball:cut_left goal:cut_both overlap:inside"
    axes:
      - {factor: ball_angle_deg, edges: [10.10597295319136, 15.089668375369746, 19.31619821443426, 25.48461991784397]}
    p_correct: [0.9166666666666666, 1, 0.5]
  - class: "ball:cut_right goal:none overlap:none"
    axes:
      - {factor: ball_angle_deg, edges: [-26.216577635369628, -21.52234643234915, -19.183574520346724, -16.86443341507816, -14.456496526150353, -9.309227500105814]}
      - {factor: ball_visible_fraction, edges: [0.014081763299236891, 0.0904362750608787, 0.1455411201293317, 0.22849417382362283, 0.3334602322459488, 0.6339151025119871]}
    p_correct: [0.21428571428571427, 0.30612244897959184, 0.2857142857142857, 0.03125, 0, 0.7419354838709677, 1, 0.9722222222222222, 0.9791666666666666, 0.8717948717948718, 0.8571428571428571, 0.967741935483871, 1, 1, 1, 0.9166666666666666, 1, 1, 1, 0.9836065573770492, 0.8936170212765957, 1, 1, 1, 1]
  - class: "ball:cut_right goal:whole overlap:none"
    axes:
      - {factor: ball_width_deg, edges: [0.1612500999007942, 3.154438689520986, 10.170998988303264]}
    p_correct: [0.2, 1]
  - class: "ball:cut_right goal:whole overlap:goal_right"
    p_correct: [0.9230769230769231]
  - class: "ball:cut_right goal:whole overlap:covering"
    p_correct: [0.8275]
  - class: "ball:cut_right goal:cut_left overlap:none"
    axes:
      - {factor: ball_angle_deg, edges: [-26.65816679815894, -22.024443453871903, -19.48124683033127, -16.341160258250262, -13.59158942352204, -9.583717444945236]}
      - {factor: goal_width_deg, edges: [0.033372387254036795, 9.518939474899245, 17.926366967075264, 21.122586447902076, 25.147785876434014, 33.33427936415694]}
    p_correct: [0.6590909090909091, 0.6590909090909091, 0.6590909090909091, 0, 0.0625, 0.25, 0.6590909090909091, 0.6590909090909091, 0.8, 0.8571428571428571, 0.8571428571428571, 0.6590909090909091, 0.6590909090909091, 1, 0.6590909090909091, 0.6590909090909091, 0.5714285714285714, 0.8888888888888888, 0.8, 0.6590909090909091, 0.6590909090909091, 0.9166666666666666, 0.9, 0.6590909090909091, 0.6590909090909091]
  - class: "ball:cut_right goal:cut_left overlap:goal_right"
    p_correct: [0.875]
  - class: "ball:cut_right goal:cut_right overlap:inside"
    axes:
      - {factor: ball_width_deg, edges: [0.01782246911188423, 2.119018326881272, 4.439461751877494, 6.784236520689075, 9.434816622874067, 17.261821364515335]}
      - {factor: goal_angle_deg, edges: [-52.93534636160241, -25.25742137331784, -20.1057700003793, -15.055727328024513, -9.57228919504077, 2.717097389160156]}
    p_correct: [0.12, 0, 0.07692307692307693, 0.16666666666666666, 0.16666666666666666, 0.6, 0.7333333333333333, 0.7272727272727273, 0.9090909090909091, 0.8461538461538461, 0.7777777777777778, 0.9473684210526315, 0.9090909090909091, 1, 0.9333333333333333, 1, 0.8666666666666667, 1, 0.9285714285714286, 1, 0.8333333333333334, 0.875, 0.8823529411764706, 0.8823529411764706, 1]
  - class: "ball:cut_right goal:cut_right overlap:covering"
    axes:
      - {factor: ball_visible_fraction, edges: [0.01924355236104982, 0.09941668073906931, 0.17030005627959438, 0.22174884713838927, 0.29204316038774036, 0.5577488664726024]}
    p_correct: [0.6923076923076923, 1, 0.9230769230769231, 1, 1]
  - class: "ball:cut_right goal:cut_both overlap:inside"
    p_correct: [0.85]
  - class: "ball:cut_both goal:none overlap:none"
    p_correct: [0.8825]
  - class: "ball:cut_both goal:whole overlap:covering"
    p_correct: [0.8275]
  - class: "ball:cut_both goal:cut_left overlap:covering"
    p_correct: [0.8275]
  - class: "ball:cut_both goal:cut_right overlap:covering"
    p_correct: [0.8275]
  - class: "ball:cut_both goal:cut_both overlap:covering"
    p_correct: [0.8275]
