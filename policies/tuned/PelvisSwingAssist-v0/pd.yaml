env_id: gaitgym/PelvisSwingAssist-v0
baseline: pd
params:
  hike: 0.49424298664619504
  wn: 19.422477235713185
  zeta: 0.6216044494619657
defaults:
  hike: 0.3
  wn: 15.0
  zeta: 1.0
objective:
  metric: final_position_error
  unit: mm
  best: 103.84788876812506
  defaults: 246.60866105962924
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
  hike:
    low: 0.0
    high: 0.5
    log: false
  wn:
    low: 5.0
    high: 40.0
    log: true
  zeta:
    low: 0.5
    high: 2.0
    log: false
budget:
  trials: 60
  episodes: 300
  env_steps: 13500
  wall_clock_s: 7.4
  sampler: optuna TPESampler(seed=0), constrained, the defaults as trial 0
command: gaitgym tune --env gaitgym/PelvisSwingAssist-v0 --policy pd --trials 60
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
    hike: 0.3
    wn: 15.0
    zeta: 1.0
  final_position_error: 246.60866105962924
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 1
  params:
    hike: 0.2744067519636624
    wn: 22.123322991714236
    zeta: 1.4041450641074658
  final_position_error: 306.5483818028994
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 2
  params:
    hike: 0.27244159149844843
    wn: 12.066141432362032
    zeta: 1.4688411695999841
  final_position_error: 306.60738503928457
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 3
  params:
    hike: 0.21879360563134626
    wn: 31.93899688326232
    zeta: 1.9454941407515438
  final_position_error: 387.36098900860543
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 4
  params:
    hike: 0.19172075941288885
    wn: 25.939939490427783
    zeta: 1.2933423796293568
  final_position_error: 408.5271323001928
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 5
  params:
    hike: 0.28402228054696615
    wn: 34.26628797364326
    zeta: 0.6065540872968305
  final_position_error: 252.41462033909633
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 6
  params:
    hike: 0.043564649850770354
    wn: 5.214696493354925
    zeta: 1.748929768321907
  final_position_error: 591.9639498059582
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 7
  params:
    hike: 0.38907837547492524
    wn: 30.525955303000305
    zeta: 1.967927513349146
  final_position_error: 219.87599021458954
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 8
  params:
    hike: 0.3995792821083618
    wn: 13.05351268653744
    zeta: 1.6707937644296833
  final_position_error: 223.81818916157584
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 9
  params:
    hike: 0.05913721293446661
    wn: 18.91804573972636
    zeta: 0.7150299311135696
  final_position_error: 580.304877698802
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 10
  params:
    hike: 0.3831694794558652
    wn: 7.104862869066024
    zeta: 0.6881901608906759
  final_position_error: 138.8745042865699
  safety_events: 3
  env_steps: 225
  feasible: true
- number: 11
  params:
    hike: 0.4763891304300578
    wn: 6.2374450082313135
    zeta: 1.280290051963228
  final_position_error: 151.22209750207134
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 12
  params:
    hike: 0.44318632997345675
    wn: 6.8509192899800535
    zeta: 0.9312811954091083
  final_position_error: 131.49404674013795
  safety_events: 2
  env_steps: 225
  feasible: true
- number: 13
  params:
    hike: 0.4065642553347263
    wn: 5.215989520231455
    zeta: 0.611484834469662
  final_position_error: 148.01664144765405
  safety_events: 3
  env_steps: 225
  feasible: true
- number: 14
  params:
    hike: 0.30698478768117643
    wn: 5.54143976589147
    zeta: 0.9668049533084159
  final_position_error: 250.46115736884002
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 15
  params:
    hike: 0.43683089004407194
    wn: 12.130936110218125
    zeta: 0.5529317075660397
  final_position_error: 112.50805795903962
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 16
  params:
    hike: 0.4996074309726313
    wn: 11.575123517023064
    zeta: 1.02559466490715
  final_position_error: 118.10822152041374
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 17
  params:
    hike: 0.42695881291529825
    wn: 15.041902545449439
    zeta: 0.9091615663800097
  final_position_error: 134.23665187790365
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 18
  params:
    hike: 0.48385127992635507
    wn: 12.815482530524754
    zeta: 1.157667943748717
  final_position_error: 128.1925995933567
  safety_events: 4
  env_steps: 225
  feasible: true
- number: 19
  params:
    hike: 0.3871534848003452
    wn: 9.809004021590424
    zeta: 1.0209546329010657
  final_position_error: 177.06024567352938
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 20
  params:
    hike: 0.4532202777248369
    wn: 7.844181780931611
    zeta: 0.5244590787163352
  final_position_error: 119.58182587871383
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 21
  params:
    hike: 0.32266864902232534
    wn: 8.586351872199899
    zeta: 0.5008293934751106
  final_position_error: 158.0908980494275
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 22
  params:
    hike: 0.48884652494883885
    wn: 11.727793391068719
    zeta: 0.6039650951821047
  final_position_error: 108.7633171204113
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 23
  params:
    hike: 0.47376158858086903
    wn: 18.446808505356753
    zeta: 1.4340327745305297
  final_position_error: 162.9352256036712
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 24
  params:
    hike: 0.49295864653311905
    wn: 13.214468396128
    zeta: 0.5886027545721635
  final_position_error: 105.90185843504139
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 25
  params:
    hike: 0.48071357207047016
    wn: 16.883525409753826
    zeta: 0.6182120783158715
  final_position_error: 104.71605109214502
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 26
  params:
    hike: 0.459611448694728
    wn: 21.91658659953387
    zeta: 0.5577077962675961
  final_position_error: 106.02137461432145
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 27
  params:
    hike: 0.46559779290468284
    wn: 25.38931947930952
    zeta: 0.7086638560791089
  final_position_error: 106.14695522071698
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 28
  params:
    hike: 0.4831663404926155
    wn: 22.566894914327342
    zeta: 0.5083105075259523
  final_position_error: 113.18815883098291
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 29
  params:
    hike: 0.3505310529696503
    wn: 16.242015598790488
    zeta: 0.6250637126332993
  final_position_error: 181.89200274083132
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 30
  params:
    hike: 0.3923629656625291
    wn: 10.671383583430936
    zeta: 0.7811900186629214
  final_position_error: 145.99964144288757
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 31
  params:
    hike: 0.4637698504413928
    wn: 25.37974135217649
    zeta: 0.7421656317476938
  final_position_error: 106.45210471583542
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 32
  params:
    hike: 0.41768666528388515
    wn: 29.153064883630822
    zeta: 0.5654812409593394
  final_position_error: 110.25202736059232
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 33
  params:
    hike: 0.3957504133444999
    wn: 28.87447576900878
    zeta: 0.7732681470706956
  final_position_error: 118.079959888129
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 34
  params:
    hike: 0.4767734656766283
    wn: 21.588204456498083
    zeta: 0.91975107277835
  final_position_error: 108.54203332014364
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 35
  params:
    hike: 0.4777409616066909
    wn: 15.127876676297335
    zeta: 0.5203035898901032
  final_position_error: 104.08068533015285
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 36
  params:
    hike: 0.49658026829463453
    wn: 15.722190868828712
    zeta: 0.7296438137490164
  final_position_error: 105.96057009824946
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 37
  params:
    hike: 0.49954988624580715
    wn: 16.269921447330642
    zeta: 0.7906336421085007
  final_position_error: 106.43858134674062
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 38
  params:
    hike: 0.4476275144517778
    wn: 9.603137310933993
    zeta: 0.720758793639271
  final_position_error: 119.99977968692158
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 39
  params:
    hike: 0.42563181038990616
    wn: 19.385573593118316
    zeta: 0.8054390367051052
  final_position_error: 117.31600839262599
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 40
  params:
    hike: 0.4581722898808007
    wn: 10.391463378978203
    zeta: 1.0347872977407027
  final_position_error: 135.26625016857105
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 41
  params:
    hike: 0.4606191773986037
    wn: 14.261800215372647
    zeta: 0.6305100381026687
  final_position_error: 109.13991489176574
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 42
  params:
    hike: 0.34535325697291497
    wn: 22.928211057953796
    zeta: 0.8376988268568772
  final_position_error: 213.54832852357657
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 43
  params:
    hike: 0.40983728536882524
    wn: 22.550528129231804
    zeta: 0.5927447616063
  final_position_error: 112.6727280486758
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 44
  params:
    hike: 0.477503574082793
    wn: 19.22345190641294
    zeta: 0.6526075354093173
  final_position_error: 104.89831851403514
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 45
  params:
    hike: 0.37479419727931684
    wn: 12.114435374162987
    zeta: 0.604560314141071
  final_position_error: 132.3814003471341
  safety_events: 4
  env_steps: 225
  feasible: true
- number: 46
  params:
    hike: 0.49424298664619504
    wn: 19.422477235713185
    zeta: 0.6216044494619657
  final_position_error: 103.84788876812506
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 47
  params:
    hike: 0.47627387765349866
    wn: 17.726738743129804
    zeta: 0.5631031597894569
  final_position_error: 104.11706091584276
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 48
  params:
    hike: 0.49326743613305823
    wn: 17.553705731558654
    zeta: 0.5023408179754331
  final_position_error: 105.85624191131203
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 49
  params:
    hike: 0.4949521925967678
    wn: 22.207279359584554
    zeta: 0.7077979134810367
  final_position_error: 104.19382582093299
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 50
  params:
    hike: 0.4041461649969814
    wn: 18.548223794749017
    zeta: 0.5052856616139528
  final_position_error: 112.3677345487768
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 51
  params:
    hike: 0.49388846697809563
    wn: 10.721719941997293
    zeta: 0.7366985667330208
  final_position_error: 112.89488881197731
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 52
  params:
    hike: 0.35408095167512893
    wn: 17.726847645652168
    zeta: 0.5160381001977529
  final_position_error: 148.73470798075124
  safety_events: 5
  env_steps: 225
  feasible: true
- number: 53
  params:
    hike: 0.39270892046654393
    wn: 17.65683615336088
    zeta: 0.667664266018718
  final_position_error: 125.83782873617686
  safety_events: 3
  env_steps: 225
  feasible: true
- number: 54
  params:
    hike: 0.45064127325669384
    wn: 17.4173052823004
    zeta: 0.7198840422464655
  final_position_error: 110.82094232060813
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 55
  params:
    hike: 0.4178861032923574
    wn: 14.152140882140017
    zeta: 0.5080054831319771
  final_position_error: 111.80043893816267
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 56
  params:
    hike: 0.47973709163194683
    wn: 17.769574712079613
    zeta: 0.6107251181950957
  final_position_error: 104.4237365191955
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 57
  params:
    hike: 0.4953557943149538
    wn: 28.541654654962556
    zeta: 0.8010120637316769
  final_position_error: 106.45662805150555
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 58
  params:
    hike: 0.44922118312701576
    wn: 17.645711264320337
    zeta: 0.5301424679097514
  final_position_error: 106.01769922224798
  safety_events: 0
  env_steps: 225
  feasible: true
- number: 59
  params:
    hike: 0.4290819571224686
    wn: 12.272799307030365
    zeta: 0.863207553683613
  final_position_error: 130.80962732826748
  safety_events: 5
  env_steps: 225
  feasible: true
