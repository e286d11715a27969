env_id: gaitgym/BionicAnkle-v0
baseline: smc
params:
  lam: 194.29124729866163
  eta: 285.18732787153607
  boundary: 1.5991025757075616
defaults:
  lam: 50.0
  eta: 20.0
  boundary: 0.2
objective:
  metric: rmse_worst_axis
  unit: deg
  best: 0.010543769218472212
  defaults: 0.02748874676690915
  tuning_seeds:
  - 1000
  - 1001
  - 1002
  - 1003
  - 1004
  episodes_per_seed: 1
  settings: nominal
rules:
  safety_events_at_most: 0
  events:
  - diverged
  speed_metric: null
  min_speed: null
  matched_to: null
space:
  lam:
    low: 10.0
    high: 500.0
    log: true
  eta:
    low: 1.0
    high: 300.0
    log: true
  boundary:
    low: 0.02
    high: 2.0
    log: true
budget:
  trials: 60
  episodes: 300
  env_steps: 213300
  wall_clock_s: 1387.5
  sampler: optuna TPESampler(seed=0), constrained, the defaults as trial 0
command: gaitgym tune --env gaitgym/BionicAnkle-v0 --policy smc --trials 60
versions:
  cpus: 2
  gaitgym: 0.1.0
  numpy: 2.4.6
  mujoco: 4.2.0
  git_commit: 60567a206e97689a270fe1b55598ca7f2605f075
  git_dirty: true
trials:
- number: 0
  params:
    lam: 50.0
    eta: 20.0
    boundary: 0.2
  rmse_worst_axis: 0.02748874676690915
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 1
  params:
    lam: 85.58894657793086
    eta: 59.10317077425307
    boundary: 0.3210382266717524
  rmse_worst_axis: 0.01861516627197215
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 2
  params:
    lam: 84.2830384509871
    eta: 11.205837185064164
    boundary: 0.3915779440242599
  rmse_worst_axis: 0.03690604338604851
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 3
  params:
    lam: 55.39206377511998
    eta: 161.81912728325779
    boundary: 1.691825305609874
  rmse_worst_axis: 0.023965015042004666
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 4
  params:
    lam: 44.81832678876279
    eta: 91.45320282946534
    boundary: 0.22846508311216737
  rmse_worst_axis: 0.03680216290305372
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 5
  params:
    lam: 92.27640583747691
    eta: 196.25245852390137
    boundary: 0.027739722490714644
  rmse_worst_axis: 0.24203591823002402
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 6
  params:
    lam: 14.061448697390064
    eta: 1.1222339994168165
    boundary: 0.925272568295117
  rmse_worst_axis: 0.357315230399803
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 7
  params:
    lam: 209.92539475792134
    eta: 142.9307209389053
    boundary: 1.8124526942523889
  rmse_worst_axis: 0.01601778428266648
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 8
  params:
    lam: 227.90110416522003
    eta: 13.904018496653068
    boundary: 0.7279278713572774
  rmse_worst_axis: 0.04369802404817382
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 9
  params:
    lam: 15.883444938205614
    eta: 38.473523622807356
    boundary: 0.038702281771190526
  rmse_worst_axis: 0.120903461011062
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 10
  params:
    lam: 453.2018463659247
    eta: 6.271764080344997
    boundary: 0.035564500627700904
  rmse_worst_axis: 2.2750811244473446
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 11
  params:
    lam: 264.51169633481516
    eta: 179.28517021327252
    boundary: 1.069829011449895
  rmse_worst_axis: 0.04069949753327698
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 12
  params:
    lam: 401.7100871047973
    eta: 57.92378687709162
    boundary: 0.1130855910283762
  rmse_worst_axis: 0.1091851117016029
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 13
  params:
    lam: 118.03262412074301
    eta: 233.87220294461093
    boundary: 0.16474343526525503
  rmse_worst_axis: 0.19048227737860426
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 14
  params:
    lam: 333.5372988368474
    eta: 35.15919161514164
    boundary: 1.8874609094999355
  rmse_worst_axis: 0.03558956088372454
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 15
  params:
    lam: 87.33126839798263
    eta: 34.84927089115364
    boundary: 1.328306730391416
  rmse_worst_axis: 0.03424835112943397
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 16
  params:
    lam: 134.65257538718535
    eta: 132.34020263480545
    boundary: 0.8665057640833455
  rmse_worst_axis: 0.014476372621219886
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 17
  params:
    lam: 152.9518629016447
    eta: 87.83280846531252
    boundary: 0.8150314724225229
  rmse_worst_axis: 0.01674839409739371
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 18
  params:
    lam: 375.97750716293126
    eta: 234.60709758612373
    boundary: 0.3582519243807109
  rmse_worst_axis: 0.16137797478759935
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 19
  params:
    lam: 82.53805437655069
    eta: 225.89416112184608
    boundary: 0.5050752841019877
  rmse_worst_axis: 0.09593738414734927
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 20
  params:
    lam: 243.32353786350654
    eta: 14.814506074372146
    boundary: 0.2185660462592092
  rmse_worst_axis: 0.03997238927847774
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 21
  params:
    lam: 134.79239501231012
    eta: 85.8702398702557
    boundary: 0.8134437626039396
  rmse_worst_axis: 0.017114959015790424
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 22
  params:
    lam: 154.63996663599036
    eta: 18.84593434652575
    boundary: 1.6923593633959848
  rmse_worst_axis: 0.04585820395027126
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 23
  params:
    lam: 432.72626973932796
    eta: 295.518341850334
    boundary: 1.6177200993115395
  rmse_worst_axis: 0.12008238279995039
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 24
  params:
    lam: 192.0311706024648
    eta: 110.20231878842716
    boundary: 0.48696939014231616
  rmse_worst_axis: 0.02139163032466001
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 25
  params:
    lam: 218.72378827216326
    eta: 69.23661325154268
    boundary: 1.327998936543577
  rmse_worst_axis: 0.02098657894705311
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 26
  params:
    lam: 246.8033955414568
    eta: 27.860168374409785
    boundary: 0.4625731106216263
  rmse_worst_axis: 0.029839826984769426
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 27
  params:
    lam: 73.74239445684103
    eta: 14.156143106298648
    boundary: 1.449930458588866
  rmse_worst_axis: 0.05597582088573568
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 28
  params:
    lam: 133.77291328840715
    eta: 108.21978025894532
    boundary: 1.8984469685727525
  rmse_worst_axis: 0.021300117756877218
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 29
  params:
    lam: 61.362375806580246
    eta: 82.90393867636278
    boundary: 0.8300601478623242
  rmse_worst_axis: 0.02260780844046521
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 30
  params:
    lam: 33.583735399812674
    eta: 58.63196934590372
    boundary: 1.9820476075603082
  rmse_worst_axis: 0.04543075103470885
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 31
  params:
    lam: 125.70034520915912
    eta: 61.44954454930927
    boundary: 0.6192874526029328
  rmse_worst_axis: 0.019003387220683725
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 32
  params:
    lam: 116.18940961426773
    eta: 117.28855929700609
    boundary: 0.238202698851494
  rmse_worst_axis: 0.06497573587425878
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 33
  params:
    lam: 116.68939562234122
    eta: 246.87451043214716
    boundary: 1.5981465746777965
  rmse_worst_axis: 0.014183430347765003
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 34
  params:
    lam: 422.0910618515748
    eta: 105.93802683363992
    boundary: 1.7595088254102529
  rmse_worst_axis: 0.12713899537394122
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 35
  params:
    lam: 224.29288557833513
    eta: 283.2482006505397
    boundary: 0.36403712853986164
  rmse_worst_axis: 0.16070813909967252
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 36
  params:
    lam: 117.09065058269105
    eta: 288.99467637625276
    boundary: 0.9937950156095661
  rmse_worst_axis: 0.026353005401701046
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 37
  params:
    lam: 194.29124729866163
    eta: 285.18732787153607
    boundary: 1.5991025757075616
  rmse_worst_axis: 0.010543769218472212
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 38
  params:
    lam: 153.19161985839474
    eta: 299.9865740442876
    boundary: 0.6040552061700531
  rmse_worst_axis: 0.11363033113748326
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 39
  params:
    lam: 90.04684977292172
    eta: 154.60338595581626
    boundary: 0.8265940214373461
  rmse_worst_axis: 0.015308093902286001
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 40
  params:
    lam: 91.73925670731484
    eta: 235.12294225801057
    boundary: 1.9202987495203168
  rmse_worst_axis: 0.017585815811543774
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 41
  params:
    lam: 66.17592765970065
    eta: 282.98552487904715
    boundary: 1.051358662245835
  rmse_worst_axis: 0.016154350700711133
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 42
  params:
    lam: 223.7499055636467
    eta: 270.9707711272015
    boundary: 1.597577097378184
  rmse_worst_axis: 0.011855014076610444
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 43
  params:
    lam: 182.39055873183744
    eta: 268.5315333902737
    boundary: 1.2759729984284862
  rmse_worst_axis: 0.012815302037305909
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 44
  params:
    lam: 477.51336950832786
    eta: 264.036895884635
    boundary: 0.9664810466319883
  rmse_worst_axis: 0.14806914943303745
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 45
  params:
    lam: 241.05214632817896
    eta: 285.14990694017837
    boundary: 0.9002148170456316
  rmse_worst_axis: 0.10369981806849571
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 46
  params:
    lam: 133.57702214615713
    eta: 229.38783239810573
    boundary: 1.8694291778826317
  rmse_worst_axis: 0.014779796457980287
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 47
  params:
    lam: 106.6813516636278
    eta: 160.74107461273667
    boundary: 1.3223267662962896
  rmse_worst_axis: 0.016461359492640694
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 48
  params:
    lam: 125.68334517639339
    eta: 199.01296582508778
    boundary: 0.5605251436304319
  rmse_worst_axis: 0.061592566569523555
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 49
  params:
    lam: 86.41587068193074
    eta: 98.81876738533042
    boundary: 1.623348469645047
  rmse_worst_axis: 0.02382869204731016
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 50
  params:
    lam: 213.01502017154516
    eta: 252.9139591758073
    boundary: 1.4348213734783484
  rmse_worst_axis: 0.01077033120068773
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 51
  params:
    lam: 303.4252215177035
    eta: 126.76379783512505
    boundary: 0.7295385153707056
  rmse_worst_axis: 0.06527345683834714
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 52
  params:
    lam: 152.76817259306915
    eta: 108.83668580114444
    boundary: 1.2554176075251642
  rmse_worst_axis: 0.01711028428540906
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 53
  params:
    lam: 192.40766645137663
    eta: 176.1284571245001
    boundary: 0.6468810013506261
  rmse_worst_axis: 0.04695389299887114
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 54
  params:
    lam: 162.76082040977087
    eta: 216.19813023562554
    boundary: 1.1593627621758105
  rmse_worst_axis: 0.011773984040537155
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 55
  params:
    lam: 334.4895248099999
    eta: 112.81401723266778
    boundary: 1.3434916666730994
  rmse_worst_axis: 0.037762767668931725
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 56
  params:
    lam: 278.41922329943844
    eta: 249.79411611119582
    boundary: 1.6181026245579972
  rmse_worst_axis: 0.04118713874051323
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 57
  params:
    lam: 152.40802532393207
    eta: 213.43384743919822
    boundary: 1.0478098146150445
  rmse_worst_axis: 0.011800955589824995
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 58
  params:
    lam: 270.17735481954367
    eta: 236.41354425428642
    boundary: 0.6849057117977739
  rmse_worst_axis: 0.12686131995763356
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 59
  params:
    lam: 171.7466822394352
    eta: 203.68865905481584
    boundary: 1.293821682764487
  rmse_worst_axis: 0.012302370974036499
  safety_events: 0
  env_steps: 3555
  feasible: true
