env_id: gaitgym/PelvisSwingAssist-v0
baseline: smc
params:
  lam: 19.22149567867858
  eta: 240.26755008995485
  boundary: 0.9032185624504988
  hike: 0.4872911370832428
defaults:
  lam: 15.0
  eta: 30.0
  boundary: 0.3
  hike: 0.3
objective:
  metric: final_position_error
  unit: mm
  best: 106.17127997460052
  defaults: 292.2119134281371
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
  lam:
    low: 5.0
    high: 50.0
    log: true
  eta:
    low: 3.0
    high: 300.0
    log: true
  boundary:
    low: 0.03
    high: 3.0
    log: true
  hike:
    low: 0.0
    high: 0.5
    log: false
budget:
  trials: 60
  episodes: 300
  env_steps: 13500
  wall_clock_s: 7.7
  sampler: optuna TPESampler(seed=0), constrained, the defaults as trial 0
command: gaitgym tune --env gaitgym/PelvisSwingAssist-v0 --policy smc --trials 60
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
    lam: 15.0
    eta: 30.0
    boundary: 0.3
    hike: 0.3
  final_position_error: 292.2119134281371
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 1
  params:
    lam: 17.692267954532756
    eta: 80.8164905785623
    boundary: 0.48155734000762873
    hike: 0.27244159149844843
  final_position_error: 303.85681609552785
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 2
  params:
    lam: 13.262481883797376
    eta: 58.736691603638974
    boundary: 0.22505863330860362
    hike: 0.4458865003910399
  final_position_error: 125.85732973966215
  safety_events: 1
  env_steps: 225
  feasible: true
- number: 3
  params:
    lam: 45.98675496284058
    eta: 17.53897836493024
    boundary: 1.1496650551478362
    hike: 0.26444745987645224
  final_position_error: 336.9322291742739
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 4
  params:
    lam: 18.4933064105144
    eta: 212.968087722177
    boundary: 0.04160958373607196
    hike: 0.043564649850770354
  final_position_error: 592.9379571646992
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 5
  params:
    lam: 5.2382762955432565
    eta: 138.7908852442675
    boundary: 1.0800273578734825
    hike: 0.4350060741234096
  final_position_error: 233.3977588990046
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 6
  params:
    lam: 47.59796075269913
    eta: 118.97025245313024
    boundary: 0.2512349060531043
    hike: 0.39026458814322773
  final_position_error: 118.76217646522878
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 7
  params:
    lam: 6.565146628073566
    eta: 57.143034252846064
    boundary: 0.05805342265678577
    hike: 0.47233445852479194
  final_position_error: 171.91189821438985
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 8
  params:
    lam: 16.627169577002913
    eta: 20.25093756478777
    boundary: 0.1014454280346087
    hike: 0.38711684471710833
  final_position_error: 211.52779942270985
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 9
  params:
    lam: 14.29289938668486
    eta: 41.11394517854705
    boundary: 0.032711529845905564
    hike: 0.30881774853793853
  final_position_error: 264.8401059234341
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 10
  params:
    lam: 37.439997868662864
    eta: 137.30628283970762
    boundary: 0.6289889513743256
    hike: 0.06944181075209446
  final_position_error: 582.5177480709881
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 11
  params:
    lam: 30.7769864215464
    eta: 139.94163801678852
    boundary: 0.07630437104987321
    hike: 0.3270530367757193
  final_position_error: 186.957570537893
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 12
  params:
    lam: 5.6156429821124165
    eta: 23.261318038612067
    boundary: 0.8264298850343353
    hike: 0.4412863138154804
  final_position_error: 249.12590948144552
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 13
  params:
    lam: 33.94463478586535
    eta: 45.205745363972525
    boundary: 0.20876112955760917
    hike: 0.33753014476116877
  final_position_error: 216.22324596087583
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 14
  params:
    lam: 43.428775782735975
    eta: 122.79380007956121
    boundary: 0.16512276398163886
    hike: 0.4734652641860929
  final_position_error: 116.17995675572232
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 15
  params:
    lam: 29.902575863193864
    eta: 145.12609525105748
    boundary: 0.131265441312967
    hike: 0.41235273042028964
  final_position_error: 115.29922641541762
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 16
  params:
    lam: 29.622255751603305
    eta: 206.4901895158352
    boundary: 0.07711592592403477
    hike: 0.4866210034389894
  final_position_error: 134.54271100745137
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 17
  params:
    lam: 20.558606952722435
    eta: 213.35689476849146
    boundary: 0.3489550409189028
    hike: 0.45824886185137814
  final_position_error: 110.24457845616794
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 18
  params:
    lam: 29.996500536067373
    eta: 275.49365286498494
    boundary: 0.3347221350169895
    hike: 0.4927378550572371
  final_position_error: 144.48024978574477
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 19
  params:
    lam: 16.453228057532712
    eta: 184.1412126511273
    boundary: 0.11763393586333974
    hike: 0.29697844969090714
  final_position_error: 253.48453542656506
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 20
  params:
    lam: 14.728564160053152
    eta: 276.39446034149836
    boundary: 0.41040599325274385
    hike: 0.34839247556979636
  final_position_error: 224.3586020570396
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 21
  params:
    lam: 49.31102948425889
    eta: 90.7729877201006
    boundary: 0.09454009922773365
    hike: 0.4121543789465785
  final_position_error: 123.47286759304691
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 22
  params:
    lam: 18.381348378386466
    eta: 181.32477779479194
    boundary: 0.2103358572819546
    hike: 0.4864391325812109
  final_position_error: 114.44960840645156
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 23
  params:
    lam: 13.077588871773871
    eta: 105.8537945175532
    boundary: 0.5776071379379469
    hike: 0.4929529577874889
  final_position_error: 116.83914070666943
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 24
  params:
    lam: 17.613906907065974
    eta: 209.53364778595557
    boundary: 0.40744023010806474
    hike: 0.4924677376636013
  final_position_error: 111.67293527573077
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 25
  params:
    lam: 18.814625048797797
    eta: 240.16512297452016
    boundary: 0.7098743932553593
    hike: 0.4771364145178786
  final_position_error: 106.34179148186483
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 26
  params:
    lam: 26.48973106244404
    eta: 273.39443373679654
    boundary: 0.7580310581953834
    hike: 0.4458895068802183
  final_position_error: 116.31266329241764
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 27
  params:
    lam: 18.798074926406024
    eta: 121.83746738863057
    boundary: 0.38945035388881727
    hike: 0.41415979500027283
  final_position_error: 121.20796115852536
  safety_events: 1
  env_steps: 225
  feasible: true
- number: 28
  params:
    lam: 22.622010861728338
    eta: 220.51662721847944
    boundary: 1.7272581923163284
    hike: 0.3414371578360985
  final_position_error: 209.22673845624254
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 29
  params:
    lam: 10.901615464885547
    eta: 296.0164998687054
    boundary: 0.8639535839122247
    hike: 0.4145218049275746
  final_position_error: 177.72003921413153
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 30
  params:
    lam: 15.15795069347098
    eta: 86.5382152731087
    boundary: 0.6832968263109509
    hike: 0.42506482845162225
  final_position_error: 143.69340022077554
  safety_events: 4
  env_steps: 225
  feasible: true
- number: 31
  params:
    lam: 22.258980305634363
    eta: 230.16830341754562
    boundary: 0.4267367020798074
    hike: 0.4642480358476314
  final_position_error: 111.13520701470595
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 32
  params:
    lam: 16.51287826429277
    eta: 152.55175492999396
    boundary: 1.4244251452391254
    hike: 0.4360510855774961
  final_position_error: 124.01119719413332
  safety_events: 1
  env_steps: 225
  feasible: true
- number: 33
  params:
    lam: 25.872384902116814
    eta: 147.51861164079205
    boundary: 0.35232029152841665
    hike: 0.4960181804137143
  final_position_error: 125.35466670098381
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 34
  params:
    lam: 23.37229105296314
    eta: 236.6279691342449
    boundary: 0.5330404383728657
    hike: 0.350172211125266
  final_position_error: 175.78208867256916
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 35
  params:
    lam: 14.325684735154237
    eta: 231.58419451000864
    boundary: 0.7977342833871991
    hike: 0.49003019909424406
  final_position_error: 108.91374320728212
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 36
  params:
    lam: 11.103126744170655
    eta: 181.4283978336357
    boundary: 0.9585658358124162
    hike: 0.49264062986363016
  final_position_error: 117.31694189460104
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 37
  params:
    lam: 16.683945549946817
    eta: 189.26705067907642
    boundary: 0.619576049777838
    hike: 0.44562029430961
  final_position_error: 118.28568636069213
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 38
  params:
    lam: 19.66253595500607
    eta: 169.96612055375698
    boundary: 0.21126334396904653
    hike: 0.39048245360877426
  final_position_error: 139.4967722446118
  safety_events: 3
  env_steps: 225
  feasible: true
- number: 39
  params:
    lam: 23.2756511450532
    eta: 85.0014112048151
    boundary: 0.30370900751790253
    hike: 0.45458422806208404
  final_position_error: 113.70123147897864
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 40
  params:
    lam: 15.78991430124827
    eta: 230.30667012794504
    boundary: 0.3281235245174114
    hike: 0.41494093593107584
  final_position_error: 129.95413461605318
  safety_events: 3
  env_steps: 225
  feasible: true
- number: 41
  params:
    lam: 20.550551099886224
    eta: 126.395172922723
    boundary: 1.1884902573505909
    hike: 0.4992126026518106
  final_position_error: 113.54765499287957
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 42
  params:
    lam: 12.311107584272076
    eta: 159.6411063630797
    boundary: 0.8367198137119274
    hike: 0.4223744597823772
  final_position_error: 173.3801788917755
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 43
  params:
    lam: 20.39612142532162
    eta: 280.4209579067465
    boundary: 0.28355194637531744
    hike: 0.4334800052324109
  final_position_error: 114.41841417786267
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 44
  params:
    lam: 13.212106637620618
    eta: 213.32151180377176
    boundary: 0.1854563856064542
    hike: 0.37625408212193423
  final_position_error: 214.01371062429536
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 45
  params:
    lam: 17.158431903836494
    eta: 266.64186849542835
    boundary: 1.334011030373108
    hike: 0.4849701981010822
  final_position_error: 106.44664641865893
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 46
  params:
    lam: 17.83001155589905
    eta: 262.23234778929316
    boundary: 1.1850718143902679
    hike: 0.49206564390727786
  final_position_error: 106.23280113908336
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 47
  params:
    lam: 18.299038700344276
    eta: 204.22779135705412
    boundary: 1.81652529417159
    hike: 0.48863238669794273
  final_position_error: 110.67603066440468
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 48
  params:
    lam: 19.22149567867858
    eta: 240.26755008995485
    boundary: 0.9032185624504988
    hike: 0.4872911370832428
  final_position_error: 106.17127997460052
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 49
  params:
    lam: 14.24228252503448
    eta: 164.8142410715854
    boundary: 0.33588007635787875
    hike: 0.46442743583427565
  final_position_error: 116.19450018653815
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 50
  params:
    lam: 16.06995854601289
    eta: 232.93254239402054
    boundary: 1.0545630674479642
    hike: 0.4716247134516428
  final_position_error: 108.41757114773225
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 51
  params:
    lam: 13.583641762536597
    eta: 285.2976272529655
    boundary: 2.2288799019389884
    hike: 0.4803961204346356
  final_position_error: 113.17053920113601
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 52
  params:
    lam: 16.41448071671119
    eta: 242.65622407731104
    boundary: 1.236478228106015
    hike: 0.4472626868316419
  final_position_error: 111.95814924538135
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 53
  params:
    lam: 14.576924394374974
    eta: 266.46960919623706
    boundary: 0.5210044570129453
    hike: 0.485898050724814
  final_position_error: 108.78652386406618
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 54
  params:
    lam: 22.202067554042756
    eta: 166.7459226264192
    boundary: 1.1766713187038649
    hike: 0.4468492874064879
  final_position_error: 114.2318214732916
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 55
  params:
    lam: 24.09061384379412
    eta: 285.281126382861
    boundary: 1.0849599385143585
    hike: 0.4804702300825641
  final_position_error: 112.38466984934769
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 56
  params:
    lam: 14.601496271158227
    eta: 280.16611535451347
    boundary: 0.32488946673453367
    hike: 0.4766073337447007
  final_position_error: 114.77576347385778
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 57
  params:
    lam: 16.470888943053588
    eta: 126.90179536012116
    boundary: 1.2231233648816917
    hike: 0.4867583327703348
  final_position_error: 114.44101217626977
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 58
  params:
    lam: 12.409352696140402
    eta: 180.18829605257602
    boundary: 1.7329914626967342
    hike: 0.43953893958279944
  final_position_error: 158.60458259198964
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 59
  params:
    lam: 18.817159244093602
    eta: 263.8493768297817
    boundary: 1.8717512818549966
    hike: 0.4224466514404541
  final_position_error: 120.30853217716219
  safety_events: 1
  env_steps: 225
  feasible: true
