env_id: gaitgym/PelvisSwingAssist-v0
baseline: optimal_informed
params:
  wn: 3.0868355900549918
  zeta: 1.8759168401627815
defaults:
  wn: 6.0
  zeta: 1.0
objective:
  metric: final_position_error
  unit: mm
  best: 33.852164272505775
  defaults: 34.63241269355907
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
  - scuff
  - swivel_past_bound
  - diverged
  speed_metric: null
  min_speed: null
  matched_to: null
space:
  wn:
    low: 1.0
    high: 30.0
    log: true
  zeta:
    low: 0.5
    high: 2.0
    log: false
budget:
  trials: 60
  episodes: 300
  env_steps: 13500
  wall_clock_s: 10.2
  sampler: optuna TPESampler(seed=0), constrained, the defaults as trial 0
command: gaitgym tune --env gaitgym/PelvisSwingAssist-v0 --policy optimal_informed
  --trials 60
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
    wn: 6.0
    zeta: 1.0
  final_position_error: 34.63241269355907
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 1
  params:
    wn: 6.466422717414559
    zeta: 1.5727840495586292
  final_position_error: 34.34787570580446
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 2
  params:
    wn: 7.768811685516967
    zeta: 1.3173247744953454
  final_position_error: 34.58558331897579
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 3
  params:
    wn: 4.2246380742484595
    zeta: 1.4688411695999841
  final_position_error: 34.11695727311128
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 4
  params:
    wn: 4.429649570464296
    zeta: 1.8376595011731196
  final_position_error: 34.035626326994404
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 5
  params:
    wn: 26.512259742974308
    zeta: 1.0751622782386665
  final_position_error: 34.324873703892436
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 6
  params:
    wn: 14.773176334293556
    zeta: 1.2933423796293568
  final_position_error: 34.74978051677802
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 7
  params:
    wn: 6.903521707993513
    zeta: 1.8883949574389916
  final_position_error: 34.26847537660417
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 8
  params:
    wn: 1.2732945242475167
    zeta: 0.6306939495523111
  final_position_error: 33.70548083717395
  safety_events: 2
  env_steps: 225
  feasible: false
- number: 9
  params:
    wn: 1.0711863369746426
    zeta: 1.748929768321907
  final_position_error: 33.58038219507741
  safety_events: 2
  env_steps: 225
  feasible: false
- number: 10
  params:
    wn: 2.1125753969695626
    zeta: 1.9690582128625114
  final_position_error: 33.70049814870451
  safety_events: 2
  env_steps: 225
  feasible: false
- number: 11
  params:
    wn: 2.5735990367672787
    zeta: 1.573709335294167
  final_position_error: 33.81896894400327
  safety_events: 1
  env_steps: 225
  feasible: false
- number: 12
  params:
    wn: 14.596683176003346
    zeta: 1.8045626183011996
  final_position_error: 34.64222418555429
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 13
  params:
    wn: 2.618999932055889
    zeta: 1.5629108996942294
  final_position_error: 33.828481636537575
  safety_events: 1
  env_steps: 225
  feasible: false
- number: 14
  params:
    wn: 4.224650663672962
    zeta: 1.0635782079027076
  final_position_error: 34.28808658290107
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 15
  params:
    wn: 17.501383575127928
    zeta: 0.5195734175966695
  final_position_error: 34.224903602904035
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 16
  params:
    wn: 3.977599534292286
    zeta: 1.658005703253221
  final_position_error: 34.02368915217046
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 17
  params:
    wn: 2.4217984969618125
    zeta: 1.7581962552135035
  final_position_error: 33.7684653305804
  safety_events: 1
  env_steps: 225
  feasible: false
- number: 18
  params:
    wn: 4.178970636721747
    zeta: 1.8527434569182852
  final_position_error: 34.001282885238986
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 19
  params:
    wn: 1.7303905958237626
    zeta: 1.208773209084655
  final_position_error: 33.713848179885666
  safety_events: 2
  env_steps: 225
  feasible: false
- number: 20
  params:
    wn: 24.446557267195598
    zeta: 1.6258834961755946
  final_position_error: 34.59429312512382
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 21
  params:
    wn: 3.5705317388528384
    zeta: 1.7655983999178178
  final_position_error: 33.940711370601896
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 22
  params:
    wn: 3.6826164243881556
    zeta: 1.944554871240175
  final_position_error: 33.919445682046124
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 23
  params:
    wn: 3.0868355900549918
    zeta: 1.8759168401627815
  final_position_error: 33.852164272505775
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 24
  params:
    wn: 11.58201439791824
    zeta: 1.9442493351460484
  final_position_error: 34.52440316200581
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 25
  params:
    wn: 1.542272951734054
    zeta: 1.7475784041403575
  final_position_error: 33.63610382147441
  safety_events: 2
  env_steps: 225
  feasible: false
- number: 26
  params:
    wn: 1.0742522874070979
    zeta: 1.988060015363304
  final_position_error: 33.56948997646767
  safety_events: 2
  env_steps: 225
  feasible: false
- number: 27
  params:
    wn: 2.871214280256266
    zeta: 1.2352675254653642
  final_position_error: 33.94187020562757
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 28
  params:
    wn: 2.303509924518894
    zeta: 0.9413840987199174
  final_position_error: 33.88127227031613
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 29
  params:
    wn: 3.014621248865327
    zeta: 0.8267127759287027
  final_position_error: 34.10549115656807
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 30
  params:
    wn: 2.3196930472000257
    zeta: 0.7656640968110713
  final_position_error: 33.928852765037405
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 31
  params:
    wn: 1.9902924431562454
    zeta: 0.7125474608584724
  final_position_error: 33.8526195395656
  safety_events: 1
  env_steps: 225
  feasible: false
- number: 32
  params:
    wn: 4.730513513353512
    zeta: 0.5943289119630621
  final_position_error: 34.782651172512615
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 33
  params:
    wn: 1.1277287147108666
    zeta: 0.8586733844389947
  final_position_error: 33.653703653639226
  safety_events: 2
  env_steps: 225
  feasible: false
- number: 34
  params:
    wn: 3.863703277711756
    zeta: 1.964573032089403
  final_position_error: 33.93811408337099
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 35
  params:
    wn: 1.5318074714817054
    zeta: 0.7862091626029347
  final_position_error: 33.73161228545886
  safety_events: 2
  env_steps: 225
  feasible: false
- number: 36
  params:
    wn: 5.492054624123492
    zeta: 1.724257451626009
  final_position_error: 34.19081486716179
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 37
  params:
    wn: 2.838199928457383
    zeta: 0.6830942204751802
  final_position_error: 34.11179493208485
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 38
  params:
    wn: 2.543495408672441
    zeta: 1.0497965904403415
  final_position_error: 33.9140877408535
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 39
  params:
    wn: 3.2527990238510722
    zeta: 1.008705091468862
  final_position_error: 34.09683990886026
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 40
  params:
    wn: 1.4404916924849596
    zeta: 1.9172574680093306
  final_position_error: 33.61247807582372
  safety_events: 2
  env_steps: 225
  feasible: false
- number: 41
  params:
    wn: 2.2557604925055057
    zeta: 0.8883287255157837
  final_position_error: 33.881386101769586
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 42
  params:
    wn: 2.3726898217282586
    zeta: 1.0015222214987376
  final_position_error: 33.88461064139876
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 43
  params:
    wn: 1.6024144005142542
    zeta: 0.9387290748874703
  final_position_error: 33.72364901767219
  safety_events: 2
  env_steps: 225
  feasible: false
- number: 44
  params:
    wn: 2.4711999657868873
    zeta: 1.0433815105837436
  final_position_error: 33.89855075539511
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 45
  params:
    wn: 5.161066544252577
    zeta: 0.9490897169127338
  final_position_error: 34.54116935633926
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 46
  params:
    wn: 3.376545102139962
    zeta: 0.5170788162115247
  final_position_error: 34.39173090680436
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 47
  params:
    wn: 1.756725879061049
    zeta: 1.625885560616081
  final_position_error: 33.676792136459696
  safety_events: 2
  env_steps: 225
  feasible: false
- number: 48
  params:
    wn: 2.1167505642766384
    zeta: 1.3916744019211391
  final_position_error: 33.763204825871995
  safety_events: 1
  env_steps: 225
  feasible: false
- number: 49
  params:
    wn: 2.0382575597230725
    zeta: 0.9388518687954204
  final_position_error: 33.817972776763995
  safety_events: 1
  env_steps: 225
  feasible: false
- number: 50
  params:
    wn: 2.7200711222828224
    zeta: 1.9040356489086943
  final_position_error: 33.796074170908604
  safety_events: 1
  env_steps: 225
  feasible: false
- number: 51
  params:
    wn: 3.811923814486762
    zeta: 0.7034325031985742
  final_position_error: 34.40682344049161
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 52
  params:
    wn: 2.127765501822397
    zeta: 1.0963042725896786
  final_position_error: 33.809984899245244
  safety_events: 1
  env_steps: 225
  feasible: false
- number: 53
  params:
    wn: 4.477119836764092
    zeta: 1.2658214814847342
  final_position_error: 34.23496151075454
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 54
  params:
    wn: 4.233037502781557
    zeta: 0.8309775762467422
  final_position_error: 34.43233550945593
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 55
  params:
    wn: 1.1854100892231738
    zeta: 1.1666363106947522
  final_position_error: 33.631346126288705
  safety_events: 2
  env_steps: 225
  feasible: false
- number: 56
  params:
    wn: 3.536978909534465
    zeta: 1.3398984184146614
  final_position_error: 34.043182449475964
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 57
  params:
    wn: 1.5698399931198415
    zeta: 0.5045173631253488
  final_position_error: 33.79027479021924
  safety_events: 2
  env_steps: 225
  feasible: false
- number: 58
  params:
    wn: 1.5342630306673608
    zeta: 1.4011290941008223
  final_position_error: 33.661203571698415
  safety_events: 2
  env_steps: 225
  feasible: false
- number: 59
  params:
    wn: 6.4614191915973995
    zeta: 1.090643540735245
  final_position_error: 34.617757088657356
  safety_events: 0
  env_steps: 225
  feasible: true
