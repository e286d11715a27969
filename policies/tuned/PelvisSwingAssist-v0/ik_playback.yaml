env_id: gaitgym/PelvisSwingAssist-v0
baseline: ik_playback
params:
  damping: 0.01860613449701174
  wn: 39.63897652668267
defaults:
  damping: 0.05
  wn: 15.0
objective:
  metric: final_position_error
  unit: mm
  best: 553.8416340512242
  defaults: 589.4053984935415
  tuning_seeds:
  - 1000
  - 1001
  - 1002
  - 1003
  - 1004
  episodes_per_seed: 1
  settings: nominal
rules:
  safety_events_at_most: 5
  events:
  - scuff
  - swivel_past_bound
  - diverged
  speed_metric: null
  min_speed: null
  matched_to: null
space:
  damping:
    low: 0.005
    high: 0.5
    log: true
  wn:
    low: 5.0
    high: 40.0
    log: true
budget:
  trials: 60
  episodes: 300
  env_steps: 13500
  wall_clock_s: 11.6
  sampler: optuna TPESampler(seed=0), constrained, the defaults as trial 0
command: gaitgym tune --env gaitgym/PelvisSwingAssist-v0 --policy ik_playback --trials
  60
versions:
  cpus: 2
  gaitgym: 0.1.0
  numpy: 2.4.6
  mujoco: 4.2.0
  git_commit: 331339fc49ee99d2998e2490b9e50123f1caee1e
  git_dirty: true
trials:
- number: 0
  params:
    damping: 0.05
    wn: 15.0
  final_position_error: 589.4053984935415
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 1
  params:
    damping: 0.06260326907499733
    wn: 22.123322991714236
  final_position_error: 578.4340981218277
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 2
  params:
    damping: 0.08025955666793813
    wn: 15.525605652947068
  final_position_error: 588.6213469731507
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 3
  params:
    damping: 0.03517868514361072
    wn: 19.154486356343405
  final_position_error: 582.9864983773178
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 4
  params:
    damping: 0.037509772218100604
    wn: 31.93899688326232
  final_position_error: 564.6367249525076
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 5
  params:
    damping: 0.4229563264024686
    wn: 11.098191148953882
  final_position_error: 604.8550293511468
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 6
  params:
    damping: 0.1916108425246393
    wn: 15.017917372302957
  final_position_error: 589.8758700675623
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 7
  params:
    damping: 0.06840047639863459
    wn: 34.26628797364326
  final_position_error: 561.2314410479642
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 8
  params:
    damping: 0.006934930622678663
    wn: 5.993156277033217
  final_position_error: 611.2459602502436
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 9
  params:
    damping: 0.0054879077096900795
    wn: 28.242338229529775
  final_position_error: 569.0896580413149
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 10
  params:
    damping: 0.08393086628276683
    wn: 6.375185077967478
  final_position_error: 609.317229139511
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 11
  params:
    damping: 0.14109697761881057
    wn: 36.358108400416896
  final_position_error: 558.7508779127894
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 12
  params:
    damping: 0.15442400788061603
    wn: 37.01139270073103
  final_position_error: 558.0159563355213
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 13
  params:
    damping: 0.3922155545214184
    wn: 38.49903238995539
  final_position_error: 578.3159512388445
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 14
  params:
    damping: 0.1887477319619411
    wn: 29.390739050315407
  final_position_error: 568.9734376802002
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 15
  params:
    damping: 0.26536232368119167
    wn: 25.068978019499266
  final_position_error: 578.4753775864141
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 16
  params:
    damping: 0.023435436550391642
    wn: 22.25017761485353
  final_position_error: 578.0773017801946
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 17
  params:
    damping: 0.012087535163759829
    wn: 39.0522156385634
  final_position_error: 554.5593818544157
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 18
  params:
    damping: 0.016789828398629966
    wn: 39.306822471244736
  final_position_error: 554.4033198659388
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 19
  params:
    damping: 0.014845919157324824
    wn: 34.513369392700035
  final_position_error: 560.9148581079164
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 20
  params:
    damping: 0.01150963645961044
    wn: 15.631934289412174
  final_position_error: 588.4824775190566
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 21
  params:
    damping: 0.005032165924915147
    wn: 37.26238627542202
  final_position_error: 557.9134206311874
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 22
  params:
    damping: 0.005897173962906228
    wn: 39.535086215754596
  final_position_error: 553.9718719734753
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 23
  params:
    damping: 0.010076920236361846
    wn: 29.45558848961547
  final_position_error: 567.5488933954091
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 24
  params:
    damping: 0.005205032361207487
    wn: 20.23556379235814
  final_position_error: 581.4715217688461
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 25
  params:
    damping: 0.00595319221294501
    wn: 11.402678169912209
  final_position_error: 596.1213042813708
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 26
  params:
    damping: 0.027171911856051074
    wn: 39.63514597345806
  final_position_error: 553.9458163255275
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 27
  params:
    damping: 0.01860613449701174
    wn: 39.63897652668267
  final_position_error: 553.8416340512242
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 28
  params:
    damping: 0.015475359327781714
    wn: 9.219549724718384
  final_position_error: 601.3778898090816
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 29
  params:
    damping: 0.03947874367330057
    wn: 38.82779393110053
  final_position_error: 554.6834811554003
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 30
  params:
    damping: 0.0546666674927285
    wn: 27.53263419254539
  final_position_error: 570.331990929901
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 31
  params:
    damping: 0.022791517543978027
    wn: 35.2913796151102
  final_position_error: 560.210999141832
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 32
  params:
    damping: 0.08094528369553652
    wn: 26.363285093590225
  final_position_error: 571.8219904468622
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 33
  params:
    damping: 0.007630276570978374
    wn: 37.96564831998569
  final_position_error: 556.3382780378311
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 34
  params:
    damping: 0.020717729965851955
    wn: 28.229684659560338
  final_position_error: 568.9467842773909
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 35
  params:
    damping: 0.013705215413107602
    wn: 23.642034535028273
  final_position_error: 575.9779875539377
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 36
  params:
    damping: 0.007067671494164248
    wn: 25.16770926020027
  final_position_error: 573.3958940007509
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 37
  params:
    damping: 0.007791882010514832
    wn: 32.84686302671582
  final_position_error: 563.1823662605167
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 38
  params:
    damping: 0.16643439347659247
    wn: 19.69272906987258
  final_position_error: 582.2763080597155
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 39
  params:
    damping: 0.018436628672378542
    wn: 24.86387636874474
  final_position_error: 573.9691147334322
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 40
  params:
    damping: 0.028460986075007542
    wn: 26.98293896745332
  final_position_error: 571.2719362705686
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 41
  params:
    damping: 0.011392213963930713
    wn: 37.038666149746874
  final_position_error: 557.3815901596845
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 42
  params:
    damping: 0.015411037240391301
    wn: 39.61706535148577
  final_position_error: 554.1283289121253
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 43
  params:
    damping: 0.031536494922009176
    wn: 30.32949024477563
  final_position_error: 566.4232538321247
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 44
  params:
    damping: 0.030046546806809103
    wn: 34.628661361463166
  final_position_error: 560.6795264550434
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 45
  params:
    damping: 0.04393160845318905
    wn: 21.95875853704595
  final_position_error: 578.8676736407024
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 46
  params:
    damping: 0.02021112057181875
    wn: 32.69329661879045
  final_position_error: 563.385799794042
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 47
  params:
    damping: 0.051886602016394064
    wn: 32.13082205838527
  final_position_error: 563.9752519601019
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 48
  params:
    damping: 0.02193175267237454
    wn: 39.45058596795841
  final_position_error: 554.3947678084471
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 49
  params:
    damping: 0.015502132776602536
    wn: 29.986438251973233
  final_position_error: 566.911725032006
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 50
  params:
    damping: 0.024630300988988333
    wn: 39.370937907500455
  final_position_error: 554.3514046731959
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 51
  params:
    damping: 0.065646829031966
    wn: 38.028678303469945
  final_position_error: 556.3271179184833
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 52
  params:
    damping: 0.024019307607871222
    wn: 37.891972898494004
  final_position_error: 556.3687870813559
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 53
  params:
    damping: 0.04723097529990819
    wn: 36.17956785296685
  final_position_error: 558.5891932338438
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 54
  params:
    damping: 0.009206466806403123
    wn: 22.672028078846505
  final_position_error: 577.5765053616848
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 55
  params:
    damping: 0.33799405361591184
    wn: 20.37267939333076
  final_position_error: 588.5740220959404
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 56
  params:
    damping: 0.48123439682655944
    wn: 30.248911380348563
  final_position_error: 591.1632949655989
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 57
  params:
    damping: 0.00920778691145601
    wn: 5.0314102241019185
  final_position_error: 614.3873536022234
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 58
  params:
    damping: 0.005329753760082412
    wn: 32.839547890784374
  final_position_error: 563.1905057734575
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 59
  params:
    damping: 0.03661813680162438
    wn: 35.23949359295221
  final_position_error: 560.5496344969024
  safety_events: 5
  env_steps: 225
  feasible: true
