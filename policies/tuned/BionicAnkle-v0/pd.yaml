env_id: gaitgym/BionicAnkle-v0
baseline: pd
params:
  wn: 250.9095133394463
  zeta: 0.5578119302489998
defaults:
  wn: 100.0
  zeta: 0.8
objective:
  metric: rmse_worst_axis
  unit: deg
  best: 0.06087136600060091
  defaults: 0.3628694936979924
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
  wn:
    low: 20.0
    high: 500.0
    log: true
  zeta:
    low: 0.3
    high: 2.0
    log: false
budget:
  trials: 60
  episodes: 300
  env_steps: 213300
  wall_clock_s: 191.5
  sampler: optuna TPESampler(seed=0), constrained, the defaults as trial 0
command: gaitgym tune --env gaitgym/BionicAnkle-v0 --policy pd --trials 60
versions:
  cpus: 2
  gaitgym: 0.1.0
  numpy: 2.4.6
  mujoco: 4.2.0
  git_commit: 9968114ab6b97720296e51cb1af7af0ce7829ea5
  git_dirty: true
trials:
- number: 0
  params:
    wn: 100.0
    zeta: 0.8
  rmse_worst_axis: 0.3628694936979924
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 1
  params:
    wn: 117.01414134690255
    zeta: 1.5158219228331131
  rmse_worst_axis: 0.2612093198179502
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 2
  params:
    wn: 139.20570522983598
    zeta: 1.2263014110947246
  rmse_worst_axis: 0.18598539903833916
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 3
  params:
    wn: 78.21210768011505
    zeta: 1.3980199922133154
  rmse_worst_axis: 0.5814423150547559
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 4
  params:
    wn: 81.79950311152078
    zeta: 1.8160141013295357
  rmse_worst_axis: 0.5230171504210215
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 5
  params:
    wn: 444.80813712114536
    zeta: 0.9518505820038221
  rmse_worst_axis: 0.3370631009623349
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 6
  params:
    wn: 255.74909304801707
    zeta: 1.1991213635799376
  rmse_worst_axis: 0.18074381056350214
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 7
  params:
    wn: 124.4864878521918
    zeta: 1.8735142850975237
  rmse_worst_axis: 0.374333755392317
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 8
  params:
    wn: 25.13819804997154
    zeta: 0.4481198094926192
  rmse_worst_axis: 6.473650171346238
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 9
  params:
    wn: 21.344898912076214
    zeta: 1.7154537374314947
  rmse_worst_axis: 6.6902951805087
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 10
  params:
    wn: 235.6817132431718
    zeta: 0.5872312686585008
  rmse_worst_axis: 0.06572894472428233
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 11
  params:
    wn: 304.9882811857005
    zeta: 0.3667543649510525
  rmse_worst_axis: 1.4406943231831213
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 12
  params:
    wn: 204.7173433819018
    zeta: 0.6299480664699957
  rmse_worst_axis: 0.08659151454655842
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 13
  params:
    wn: 184.72814527915475
    zeta: 0.56437305756296
  rmse_worst_axis: 0.106404893755679
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 14
  params:
    wn: 53.97001729919105
    zeta: 0.832934532966215
  rmse_worst_axis: 1.2555271113340658
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 15
  params:
    wn: 165.0726497808566
    zeta: 0.5699792258515284
  rmse_worst_axis: 0.1332237441588542
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 16
  params:
    wn: 462.1052247798909
    zeta: 0.6185182325593774
  rmse_worst_axis: 1.1647257111810831
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 17
  params:
    wn: 419.02300014030425
    zeta: 1.7701434957436528
  rmse_worst_axis: 0.2595963032346329
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 18
  params:
    wn: 227.94311927913427
    zeta: 0.9212082690064392
  rmse_worst_axis: 0.09263425857286428
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 19
  params:
    wn: 288.7028738666666
    zeta: 0.6186633142464322
  rmse_worst_axis: 0.08073672269034025
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 20
  params:
    wn: 146.74481319772676
    zeta: 0.37177131388384543
  rmse_worst_axis: 0.16926084639099928
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 21
  params:
    wn: 290.9737702367478
    zeta: 0.5625905075656847
  rmse_worst_axis: 0.12167416120155852
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 22
  params:
    wn: 187.66231504306063
    zeta: 0.7503831480657894
  rmse_worst_axis: 0.10287950060914523
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 23
  params:
    wn: 90.50091705897904
    zeta: 1.0556762096568124
  rmse_worst_axis: 0.4403725599653477
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 24
  params:
    wn: 319.67338955466494
    zeta: 0.8075242837168769
  rmse_worst_axis: 0.1633062472718095
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 25
  params:
    wn: 219.51229465575838
    zeta: 0.30200848272949493
  rmse_worst_axis: 0.14167283797787572
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 26
  params:
    wn: 66.75207276767368
    zeta: 0.5648943202706569
  rmse_worst_axis: 0.8265244674990248
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 27
  params:
    wn: 430.75419787432793
    zeta: 0.3539866748912986
  rmse_worst_axis: 4.978980495583502
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 28
  params:
    wn: 47.031225999342574
    zeta: 1.2207609139954514
  rmse_worst_axis: 1.6049800704726285
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 29
  params:
    wn: 129.74027916002035
    zeta: 0.8736200652065643
  rmse_worst_axis: 0.2150515087054803
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 30
  params:
    wn: 441.618711093695
    zeta: 1.2948491694054076
  rmse_worst_axis: 0.2736977381231255
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 31
  params:
    wn: 53.403397526471586
    zeta: 1.044099760055409
  rmse_worst_axis: 1.2643390383900923
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 32
  params:
    wn: 373.9420155213912
    zeta: 0.6247018232717716
  rmse_worst_axis: 0.4249954176890867
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 33
  params:
    wn: 175.9850621390213
    zeta: 1.389945829207444
  rmse_worst_axis: 0.21110961356329386
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 34
  params:
    wn: 258.0623030535225
    zeta: 0.945383610591231
  rmse_worst_axis: 0.12681712278120202
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 35
  params:
    wn: 226.71468344432392
    zeta: 0.4454998378235795
  rmse_worst_axis: 0.07185844128669787
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 36
  params:
    wn: 103.64147662161209
    zeta: 0.42242115385034973
  rmse_worst_axis: 0.34002368800276184
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 37
  params:
    wn: 231.3013061167336
    zeta: 0.5570720321690126
  rmse_worst_axis: 0.06826234779031308
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 38
  params:
    wn: 99.80643466064792
    zeta: 0.6206657847010901
  rmse_worst_axis: 0.3655939400895759
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 39
  params:
    wn: 156.46006500581817
    zeta: 1.0327455623875645
  rmse_worst_axis: 0.14765745227984725
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 40
  params:
    wn: 344.12347261042345
    zeta: 1.0516247920888293
  rmse_worst_axis: 0.19129990127734328
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 41
  params:
    wn: 138.0503597125623
    zeta: 0.646093940564572
  rmse_worst_axis: 0.19042667370263153
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 42
  params:
    wn: 231.81602921421683
    zeta: 0.5019724790984738
  rmse_worst_axis: 0.0683278478745624
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 43
  params:
    wn: 210.2390483549937
    zeta: 0.4396067558441866
  rmse_worst_axis: 0.08285757928256862
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 44
  params:
    wn: 238.7658170092196
    zeta: 0.7546659806674979
  rmse_worst_axis: 0.06385003592768758
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 45
  params:
    wn: 232.1972063076411
    zeta: 0.7496523063854126
  rmse_worst_axis: 0.06740288432986782
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 46
  params:
    wn: 241.6386519799199
    zeta: 0.7665708762249609
  rmse_worst_axis: 0.06242354400798309
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 47
  params:
    wn: 412.55360871420515
    zeta: 0.7406796554023592
  rmse_worst_axis: 0.4395240303095263
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 48
  params:
    wn: 194.79304109454492
    zeta: 0.8762691490459394
  rmse_worst_axis: 0.09542594236002318
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 49
  params:
    wn: 393.01510638764876
    zeta: 0.5128791542493218
  rmse_worst_axis: 1.3259014601183856
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 50
  params:
    wn: 45.52135028338268
    zeta: 1.4116113647185724
  rmse_worst_axis: 1.68149080467355
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 51
  params:
    wn: 228.35116895880134
    zeta: 0.7136387909220634
  rmse_worst_axis: 0.06965850352801815
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 52
  params:
    wn: 312.51420996916005
    zeta: 0.7192562075073575
  rmse_worst_axis: 0.14631487304566976
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 53
  params:
    wn: 155.9314051340002
    zeta: 0.8223986247557774
  rmse_worst_axis: 0.14892987673242392
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 54
  params:
    wn: 250.9095133394463
    zeta: 0.5578119302489998
  rmse_worst_axis: 0.06087136600060091
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 55
  params:
    wn: 348.09407355451634
    zeta: 0.9026955152488824
  rmse_worst_axis: 0.1994729195209138
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 56
  params:
    wn: 192.4157985953348
    zeta: 1.0350334606666314
  rmse_worst_axis: 0.11487379033255907
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 57
  params:
    wn: 278.58594221542864
    zeta: 0.45369951206639814
  rmse_worst_axis: 0.1390407851524284
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 58
  params:
    wn: 177.3609406674705
    zeta: 0.31165882371530407
  rmse_worst_axis: 0.11702706694724199
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 59
  params:
    wn: 175.73591625782555
    zeta: 0.66800056994805
  rmse_worst_axis: 0.1174017120723376
  safety_events: 0
  env_steps: 3555
  feasible: true
