env_id: gaitgym/BionicAnkle-v0
baseline: computed_torque
params:
  wn: 221.70199520763987
  zeta: 0.7256270043755368
defaults:
  wn: 100.0
  zeta: 0.8
objective:
  metric: rmse_worst_axis
  unit: deg
  best: 0.007903915104641019
  defaults: 0.01698985234043863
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
  wall_clock_s: 520.9
  sampler: optuna TPESampler(seed=0), constrained, the defaults as trial 0
command: gaitgym tune --env gaitgym/BionicAnkle-v0 --policy computed_torque --trials
  60
versions:
  cpus: 2
  gaitgym: 0.1.0
  numpy: 2.4.6
  mujoco: 4.2.0
  git_commit: 1f54822047251834f9ec56e2070c0d7bfa92b1c3
  git_dirty: false
trials:
- number: 0
  params:
    wn: 100.0
    zeta: 0.8
  rmse_worst_axis: 0.01698985234043863
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 1
  params:
    wn: 117.01414134690255
    zeta: 1.5158219228331131
  rmse_worst_axis: 0.020185575897687852
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 2
  params:
    wn: 139.20570522983598
    zeta: 1.2263014110947246
  rmse_worst_axis: 0.01534129626068274
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 3
  params:
    wn: 78.21210768011505
    zeta: 1.3980199922133154
  rmse_worst_axis: 0.0259956176131401
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 4
  params:
    wn: 81.79950311152078
    zeta: 1.8160141013295357
  rmse_worst_axis: 0.028803923655136426
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 5
  params:
    wn: 444.80813712114536
    zeta: 0.9518505820038221
  rmse_worst_axis: 0.33893166312178946
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 6
  params:
    wn: 255.74909304801707
    zeta: 1.1991213635799376
  rmse_worst_axis: 0.1286214808125628
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 7
  params:
    wn: 124.4864878521918
    zeta: 1.8735142850975237
  rmse_worst_axis: 0.1645094632536587
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 8
  params:
    wn: 25.13819804997154
    zeta: 0.4481198094926192
  rmse_worst_axis: 0.05671948106104933
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 9
  params:
    wn: 21.344898912076214
    zeta: 1.7154537374314947
  rmse_worst_axis: 0.0671207662214576
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 10
  params:
    wn: 30.97890530963217
    zeta: 1.098839010069234
  rmse_worst_axis: 0.046951518866353736
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 11
  params:
    wn: 74.12189910099286
    zeta: 0.7726720925009534
  rmse_worst_axis: 0.02153724412200054
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 12
  params:
    wn: 186.32228217051136
    zeta: 0.3954591484812003
  rmse_worst_axis: 0.01438345933356761
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 13
  params:
    wn: 247.98785631995253
    zeta: 0.3693340525393499
  rmse_worst_axis: 0.1153295821487346
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 14
  params:
    wn: 194.1514371327273
    zeta: 0.5891507843497233
  rmse_worst_axis: 0.008913557038971256
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 15
  params:
    wn: 158.67482450118283
    zeta: 0.5516512500537268
  rmse_worst_axis: 0.01102778546131571
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 16
  params:
    wn: 450.14781968474915
    zeta: 0.6194760645198004
  rmse_worst_axis: 1.0874593326828084
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 17
  params:
    wn: 419.02300014030425
    zeta: 1.7701434957436528
  rmse_worst_axis: 0.2488144626503781
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 18
  params:
    wn: 95.90555035488491
    zeta: 0.35543967636233265
  rmse_worst_axis: 0.020014485496200017
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 19
  params:
    wn: 56.98806823194366
    zeta: 0.31900834824105323
  rmse_worst_axis: 0.029003992802502654
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 20
  params:
    wn: 198.11000939225264
    zeta: 0.7294748619520991
  rmse_worst_axis: 0.008127196600819874
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 21
  params:
    wn: 180.76922443858766
    zeta: 0.6653095653319191
  rmse_worst_axis: 0.009014443578243969
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 22
  params:
    wn: 225.82755765420902
    zeta: 0.7869519910535209
  rmse_worst_axis: 0.007955666310003778
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 23
  params:
    wn: 289.7476090328965
    zeta: 0.6779549846721673
  rmse_worst_axis: 0.05789842008637186
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 24
  params:
    wn: 313.32974559275095
    zeta: 0.8852994627195195
  rmse_worst_axis: 0.13845011106116267
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 25
  params:
    wn: 496.5026783142735
    zeta: 1.4890438321739268
  rmse_worst_axis: 0.2806321135151199
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 26
  params:
    wn: 184.63609344497888
    zeta: 1.1101996706321833
  rmse_worst_axis: 0.023218822370864832
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 27
  params:
    wn: 278.2919692477074
    zeta: 1.4642388678074019
  rmse_worst_axis: 0.18847814677401067
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 28
  params:
    wn: 152.80608595794104
    zeta: 0.8815721237862254
  rmse_worst_axis: 0.01160459702634285
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 29
  params:
    wn: 470.75543680412346
    zeta: 0.390248819604179
  rmse_worst_axis: 5.6057976079375145
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 30
  params:
    wn: 321.4693456034325
    zeta: 1.066952421988368
  rmse_worst_axis: 0.15275778112469987
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 31
  params:
    wn: 215.12135249262235
    zeta: 0.8342396321834249
  rmse_worst_axis: 0.007976475611411068
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 32
  params:
    wn: 117.48823150665294
    zeta: 0.6563809889424376
  rmse_worst_axis: 0.014201854662077823
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 33
  params:
    wn: 101.1065422764977
    zeta: 0.9893492535642898
  rmse_worst_axis: 0.01815685762117522
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 34
  params:
    wn: 221.70199520763987
    zeta: 0.7256270043755368
  rmse_worst_axis: 0.007903915104641019
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 35
  params:
    wn: 243.77101322691175
    zeta: 0.8228356238184988
  rmse_worst_axis: 0.017937919169776568
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 36
  params:
    wn: 88.10105413202875
    zeta: 0.4942718286148774
  rmse_worst_axis: 0.018523890953884507
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 37
  params:
    wn: 262.89713105398675
    zeta: 0.5048246356413695
  rmse_worst_axis: 0.05880714260784564
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 38
  params:
    wn: 397.64547016394613
    zeta: 1.3061899114374163
  rmse_worst_axis: 0.22317873542403305
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 39
  params:
    wn: 147.8237583140306
    zeta: 0.40127722561376544
  rmse_worst_axis: 0.014661931716518117
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 40
  params:
    wn: 217.34439013750128
    zeta: 0.9251189494326945
  rmse_worst_axis: 0.017091991245217344
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 41
  params:
    wn: 369.09971192810366
    zeta: 0.7475688270029337
  rmse_worst_axis: 0.2844826727182904
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 42
  params:
    wn: 367.01658864812487
    zeta: 0.49495639733335056
  rmse_worst_axis: 1.0059812902536147
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 43
  params:
    wn: 233.9501118447324
    zeta: 0.7159837332617783
  rmse_worst_axis: 0.008099512602626929
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 44
  params:
    wn: 49.03491880750764
    zeta: 1.734590425409881
  rmse_worst_axis: 0.039148538272122176
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 45
  params:
    wn: 120.46691204195236
    zeta: 0.5056957855028938
  rmse_worst_axis: 0.014444436580146366
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 46
  params:
    wn: 491.41021955533233
    zeta: 0.7532323835120094
  rmse_worst_axis: 0.9326517824446862
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 47
  params:
    wn: 140.1996237874259
    zeta: 1.0734628438955378
  rmse_worst_axis: 0.014073725506109852
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 48
  params:
    wn: 135.8684003163721
    zeta: 0.7138489751594236
  rmse_worst_axis: 0.012413774570492317
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 49
  params:
    wn: 499.91068106729864
    zeta: 1.109300585650665
  rmse_worst_axis: 0.38452899402914403
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 50
  params:
    wn: 73.76485760791095
    zeta: 0.6661120940652562
  rmse_worst_axis: 0.021064256657095267
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 51
  params:
    wn: 184.2563172140999
    zeta: 0.7663337406676929
  rmse_worst_axis: 0.00879874937713005
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 52
  params:
    wn: 191.03100768930446
    zeta: 0.8206798698315115
  rmse_worst_axis: 0.008553327212132963
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 53
  params:
    wn: 238.44954313392202
    zeta: 1.0169066082003735
  rmse_worst_axis: 0.06797951753037929
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 54
  params:
    wn: 196.11999024020866
    zeta: 0.8631384457539234
  rmse_worst_axis: 0.008498428336695707
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 55
  params:
    wn: 66.23094706945946
    zeta: 0.8996659586036789
  rmse_worst_axis: 0.024514667868301653
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 56
  params:
    wn: 409.0894563362382
    zeta: 0.8460924447678047
  rmse_worst_axis: 0.30651409613636843
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 57
  params:
    wn: 239.3309107074928
    zeta: 0.6806194645369471
  rmse_worst_axis: 0.008453342446652932
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 58
  params:
    wn: 230.0050940284079
    zeta: 0.7224137627268603
  rmse_worst_axis: 0.007997211076148942
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 59
  params:
    wn: 306.04386251453485
    zeta: 0.3512577480268278
  rmse_worst_axis: 2.225426134748216
  safety_events: 0
  env_steps: 3555
  feasible: true
