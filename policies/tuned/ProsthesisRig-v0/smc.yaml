env_id: gaitgym/ProsthesisRig-v0
baseline: smc
params:
  lam.0: 12.432414162510472
  lam.1: 19.56597826957831
  eta.0: 5.303414451964061
  eta.1: 38.068260558663646
  boundary.0: 0.039910796601615006
  boundary.1: 0.21751484271342936
defaults:
  lam.0: 20.0
  lam.1: 20.0
  eta.0: 15.0
  eta.1: 60.0
  boundary.0: 0.05
  boundary.1: 0.5
objective:
  metric: rmse_thigh
  unit: deg
  best: 0.1991073014810396
  defaults: 0.21798026000949924
  tuning_seeds:
  - 1000
  - 1001
  - 1002
  - 1003
  - 1004
  episodes_per_seed: 1
  settings: nominal
rules:
  safety_events_at_most: 2
  events:
  - belt_slip
  - rail_saturation
  - diverged
  speed_metric: null
  min_speed: null
  matched_to: null
space:
  lam.0:
    low: 3.0
    high: 100.0
    log: true
  lam.1:
    low: 3.0
    high: 100.0
    log: true
  eta.0:
    low: 1.0
    high: 200.0
    log: true
  eta.1:
    low: 5.0
    high: 600.0
    log: true
  boundary.0:
    low: 0.005
    high: 0.5
    log: true
  boundary.1:
    low: 0.05
    high: 5.0
    log: true
budget:
  trials: 60
  episodes: 300
  env_steps: 182400
  wall_clock_s: 69.2
  sampler: optuna TPESampler(seed=0), constrained, the defaults as trial 0
command: gaitgym tune --env gaitgym/ProsthesisRig-v0 --policy smc --trials 60
versions:
  cpus: 2
  gaitgym: 0.1.0
  numpy: 2.4.6
  mujoco: 4.2.0
  git_commit: 1f54822047251834f9ec56e2070c0d7bfa92b1c3
  git_dirty: true
trials:
- number: 0
  params:
    lam.0: 20.0
    lam.1: 20.0
    eta.0: 15.0
    eta.1: 60.0
    boundary.0: 0.05
    boundary.1: 0.5
  rmse_thigh: 0.21798026000949924
  safety_events: 2
  env_steps: 3040
  feasible: true
- number: 1
  params:
    lam.0: 20.554062603826996
    lam.1: 36.83561622766077
    eta.0: 24.376795198947093
    eta.1: 67.9017394334115
    boundary.0: 0.03517868514361072
    boundary.1: 0.9789448600606498
  rmse_thigh: 0.2122346092757031
  safety_events: 2
  env_steps: 3040
  feasible: true
- number: 2
  params:
    lam.0: 13.915971093684705
    lam.1: 68.42005252111363
    eta.0: 164.97453678198755
    eta.1: 31.348330674921403
    boundary.0: 0.1916108425246393
    boundary.1: 0.5711627077804184
  rmse_thigh: 0.1322793553532569
  safety_events: 10
  env_steps: 3040
  feasible: false
- number: 3
  params:
    lam.0: 21.98792481003604
    lam.1: 77.03581860694172
    eta.0: 1.4569884221235914
    eta.1: 7.588005032642817
    boundary.0: 0.0054879077096900795
    boundary.1: 2.3131814207377923
  rmse_thigh: 1.0921035197265714
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 4
  params:
    lam.0: 45.936682875202884
    lam.1: 63.39343187353681
    eta.0: 178.57890669823365
    eta.1: 229.38525810562675
    boundary.0: 0.041872484342184046
    boundary.1: 1.8198196783931937
  rmse_thigh: 0.13781611753210493
  safety_events: 8
  env_steps: 3040
  feasible: false
- number: 5
  params:
    lam.0: 4.54191355323843
    lam.1: 28.29067937416781
    eta.0: 2.1372740576773146
    eta.1: 460.37093845459714
    boundary.0: 0.05529255362848229
    boundary.1: 0.3375156260797962
  rmse_thigh: 0.18990295313834923
  safety_events: 10
  env_steps: 3040
  feasible: false
- number: 6
  params:
    lam.0: 7.585904540707066
    lam.1: 45.30908420561028
    eta.0: 11.21025771924291
    eta.1: 76.00588328688534
    boundary.0: 0.005451921640984263
    boundary.1: 0.8594903371659688
  rmse_thigh: 0.13734195429121976
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 7
  params:
    lam.0: 25.66071900093056
    lam.1: 26.099784759559473
    eta.0: 148.45425060455634
    eta.1: 130.7970603592925
    boundary.0: 0.02618097436709573
    boundary.1: 0.3741398018810396
  rmse_thigh: 0.23350751350980223
  safety_events: 7
  env_steps: 3040
  feasible: false
- number: 8
  params:
    lam.0: 34.636099217668786
    lam.1: 3.70541918177816
    eta.0: 34.217652568599945
    eta.1: 123.97887344277291
    boundary.0: 0.013174529870578064
    boundary.1: 0.09053627033315538
  rmse_thigh: 1.3862135745679938
  safety_events: 8
  env_steps: 3040
  feasible: false
- number: 9
  params:
    lam.0: 9.06735012874751
    lam.1: 10.74010821438568
    eta.0: 20.513505027141395
    eta.1: 40.82273009717345
    boundary.0: 0.4739337974317336
    boundary.1: 0.07999440746315747
  rmse_thigh: 0.2808914409120562
  safety_events: 10
  env_steps: 3040
  feasible: false
- number: 10
  params:
    lam.0: 28.952843088145023
    lam.1: 36.78279326380421
    eta.0: 5.594368553877741
    eta.1: 236.91350057861982
    boundary.0: 0.12041131125177625
    boundary.1: 2.1147946890134497
  rmse_thigh: 0.13646791738146763
  safety_events: 3
  env_steps: 3040
  feasible: false
- number: 11
  params:
    lam.0: 15.16553339863048
    lam.1: 44.683537188929535
    eta.0: 23.75557026972326
    eta.1: 34.11055394892574
    boundary.0: 0.0747001963516045
    boundary.1: 1.1125791942561203
  rmse_thigh: 0.2836113951876849
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 12
  params:
    lam.0: 15.158470513251084
    lam.1: 24.420688617773536
    eta.0: 6.42033227727118
    eta.1: 31.23713496696565
    boundary.0: 0.04460331903595541
    boundary.1: 0.3769180749611566
  rmse_thigh: 0.23129680572835984
  safety_events: 1
  env_steps: 3040
  feasible: true
- number: 13
  params:
    lam.0: 8.423036420400939
    lam.1: 14.807237032113566
    eta.0: 37.40741466057061
    eta.1: 61.84561919178467
    boundary.0: 0.019787287353031036
    boundary.1: 0.6908643318169365
  rmse_thigh: 0.2801649681593725
  safety_events: 10
  env_steps: 3040
  feasible: false
- number: 14
  params:
    lam.0: 26.38165530213091
    lam.1: 62.28393752268513
    eta.0: 15.892894410568573
    eta.1: 58.24611781985529
    boundary.0: 0.012793449982307633
    boundary.1: 0.3419640561991774
  rmse_thigh: 0.11357052787491914
  safety_events: 9
  env_steps: 3040
  feasible: false
- number: 15
  params:
    lam.0: 64.4116442064225
    lam.1: 20.23081736650943
    eta.0: 17.701379485477975
    eta.1: 117.64661476212687
    boundary.0: 0.04154953524703161
    boundary.1: 1.2998932627048998
  rmse_thigh: 0.23176965512533504
  safety_events: 2
  env_steps: 3040
  feasible: true
- number: 16
  params:
    lam.0: 12.23454521798899
    lam.1: 21.101903144489267
    eta.0: 32.24778870389058
    eta.1: 396.80553151703714
    boundary.0: 0.018975834659672404
    boundary.1: 1.473859640451142
  rmse_thigh: 0.1632999252858843
  safety_events: 10
  env_steps: 3040
  feasible: false
- number: 17
  params:
    lam.0: 6.843822539488913
    lam.1: 13.957164464358845
    eta.0: 17.738109208863182
    eta.1: 126.05546167843875
    boundary.0: 0.16007098696358882
    boundary.1: 1.07021494717386
  rmse_thigh: 0.22784430551932586
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 18
  params:
    lam.0: 9.8520594098191
    lam.1: 43.46225530380578
    eta.0: 40.54603033481965
    eta.1: 120.67182239873813
    boundary.0: 0.08453805955309654
    boundary.1: 1.2114099227524298
  rmse_thigh: 0.12848468570412108
  safety_events: 10
  env_steps: 3040
  feasible: false
- number: 19
  params:
    lam.0: 20.93014470985181
    lam.1: 26.323645632125793
    eta.0: 4.477572293831533
    eta.1: 23.46911223450218
    boundary.0: 0.12179218335185096
    boundary.1: 1.1203379269435234
  rmse_thigh: 0.6717576192209217
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 20
  params:
    lam.0: 10.479263344836975
    lam.1: 22.034130839295823
    eta.0: 8.038817311799319
    eta.1: 183.16915790415092
    boundary.0: 0.022459424833290442
    boundary.1: 0.3011283561823829
  rmse_thigh: 0.3060938877081585
  safety_events: 7
  env_steps: 3040
  feasible: false
- number: 21
  params:
    lam.0: 22.924793599637603
    lam.1: 23.012008590772734
    eta.0: 5.9312886387282004
    eta.1: 39.1238134253813
    boundary.0: 0.029851050735121547
    boundary.1: 0.6225474541308121
  rmse_thigh: 0.2654346582921726
  safety_events: 1
  env_steps: 3040
  feasible: true
- number: 22
  params:
    lam.0: 30.689118602192817
    lam.1: 25.18904580502693
    eta.0: 41.11559250215651
    eta.1: 34.20260597148521
    boundary.0: 0.045233043204728776
    boundary.1: 2.1878491495465178
  rmse_thigh: 0.8466551431616841
  safety_events: 10
  env_steps: 3040
  feasible: false
- number: 23
  params:
    lam.0: 15.343908531280439
    lam.1: 13.097113951994695
    eta.0: 7.546617824177152
    eta.1: 44.886438971338166
    boundary.0: 0.04779601992634574
    boundary.1: 0.22417938663476197
  rmse_thigh: 0.22217544346603213
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 24
  params:
    lam.0: 17.846865847292953
    lam.1: 22.353650528764398
    eta.0: 13.569877382326611
    eta.1: 54.61726107838325
    boundary.0: 0.020350526843009364
    boundary.1: 1.7975576878311574
  rmse_thigh: 0.4594010253213878
  safety_events: 3
  env_steps: 3040
  feasible: false
- number: 25
  params:
    lam.0: 14.305228733462503
    lam.1: 29.919858758788838
    eta.0: 8.2140596123631
    eta.1: 87.78619786872345
    boundary.0: 0.08180009915905363
    boundary.1: 0.354295727210102
  rmse_thigh: 0.13613897841127243
  safety_events: 9
  env_steps: 3040
  feasible: false
- number: 26
  params:
    lam.0: 28.704540786768096
    lam.1: 13.869920984444835
    eta.0: 7.1129624419733455
    eta.1: 114.0224526052069
    boundary.0: 0.02577378662167581
    boundary.1: 1.2121653277219968
  rmse_thigh: 0.2906112667044528
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 27
  params:
    lam.0: 14.475241545135159
    lam.1: 16.354791444064578
    eta.0: 23.32013433652574
    eta.1: 33.26878848802293
    boundary.0: 0.03979006101676297
    boundary.1: 0.27618897907603013
  rmse_thigh: 0.22577407792647639
  safety_events: 3
  env_steps: 3040
  feasible: false
- number: 28
  params:
    lam.0: 25.23622707542897
    lam.1: 21.494276054579156
    eta.0: 12.608777182854412
    eta.1: 26.582583727493738
    boundary.0: 0.08778471434534632
    boundary.1: 0.22243578051512075
  rmse_thigh: 0.21888269710823383
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 29
  params:
    lam.0: 20.2407629452512
    lam.1: 9.572225794134388
    eta.0: 6.220541898498147
    eta.1: 31.266386620410707
    boundary.0: 0.12142709179052605
    boundary.1: 0.6113179052870452
  rmse_thigh: 0.6808976464655377
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 30
  params:
    lam.0: 21.91189613246296
    lam.1: 48.4367240888197
    eta.0: 10.807776130468739
    eta.1: 34.890354616002114
    boundary.0: 0.021162864560426837
    boundary.1: 1.4711159025027671
  rmse_thigh: 0.29684175824115194
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 31
  params:
    lam.0: 26.54493935996874
    lam.1: 20.421169976427482
    eta.0: 3.7424695843902276
    eta.1: 67.31961276982126
    boundary.0: 0.06618822539948012
    boundary.1: 0.5249340324369163
  rmse_thigh: 0.1525753792476889
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 32
  params:
    lam.0: 21.74755990032532
    lam.1: 38.62665772773589
    eta.0: 20.9763890705771
    eta.1: 63.21677655918821
    boundary.0: 0.05667126093774661
    boundary.1: 2.3729553609133283
  rmse_thigh: 0.3256775597965003
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 33
  params:
    lam.0: 16.738832627006364
    lam.1: 16.973488774111352
    eta.0: 6.395145705020594
    eta.1: 32.76661449506676
    boundary.0: 0.031825199960468425
    boundary.1: 0.14794237629517
  rmse_thigh: 0.2083137289524754
  safety_events: 2
  env_steps: 3040
  feasible: true
- number: 34
  params:
    lam.0: 14.609291273372673
    lam.1: 29.18280101263324
    eta.0: 29.056613121911603
    eta.1: 43.83202156456411
    boundary.0: 0.07148714801605664
    boundary.1: 0.6439694242910131
  rmse_thigh: 0.23269080376421983
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 35
  params:
    lam.0: 16.804810342925176
    lam.1: 12.416723394865407
    eta.0: 10.157728882538077
    eta.1: 22.047378212795
    boundary.0: 0.06879035244049708
    boundary.1: 0.15825699035398216
  rmse_thigh: 0.32490588805857906
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 36
  params:
    lam.0: 13.668568462523748
    lam.1: 16.230144041296956
    eta.0: 16.088164472782292
    eta.1: 73.64567448096955
    boundary.0: 0.029054563313563472
    boundary.1: 0.10585426111940313
  rmse_thigh: 0.36502223678188106
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 37
  params:
    lam.0: 15.32608860844873
    lam.1: 21.167627823715794
    eta.0: 26.080205581629656
    eta.1: 80.06876277121358
    boundary.0: 0.035920918279762216
    boundary.1: 0.4460306425565885
  rmse_thigh: 0.18664016951279144
  safety_events: 7
  env_steps: 3040
  feasible: false
- number: 38
  params:
    lam.0: 22.411083002514236
    lam.1: 13.138460129019299
    eta.0: 8.777375476315267
    eta.1: 30.902662575091615
    boundary.0: 0.0376915347619649
    boundary.1: 0.0879930188883089
  rmse_thigh: 0.26312098643961646
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 39
  params:
    lam.0: 19.18372518641672
    lam.1: 18.680557461118703
    eta.0: 6.82247597379361
    eta.1: 18.08418000357757
    boundary.0: 0.03394050413940198
    boundary.1: 0.25753539801617303
  rmse_thigh: 0.3128183505080859
  safety_events: 1
  env_steps: 3040
  feasible: true
- number: 40
  params:
    lam.0: 12.387906941213899
    lam.1: 13.598718641204929
    eta.0: 10.895808833796186
    eta.1: 43.483434663473105
    boundary.0: 0.05180512325633689
    boundary.1: 0.3750823060168412
  rmse_thigh: 0.24793494766379293
  safety_events: 1
  env_steps: 3040
  feasible: true
- number: 41
  params:
    lam.0: 23.169299333448283
    lam.1: 15.430955578349764
    eta.0: 12.81461882016774
    eta.1: 56.56006832263281
    boundary.0: 0.11937723554668322
    boundary.1: 0.1982528723405473
  rmse_thigh: 0.2529484007742906
  safety_events: 6
  env_steps: 3040
  feasible: false
- number: 42
  params:
    lam.0: 12.432414162510472
    lam.1: 19.56597826957831
    eta.0: 5.303414451964061
    eta.1: 38.068260558663646
    boundary.0: 0.039910796601615006
    boundary.1: 0.21751484271342936
  rmse_thigh: 0.1991073014810396
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 43
  params:
    lam.0: 14.582849627509558
    lam.1: 11.893649623783928
    eta.0: 13.717859366582129
    eta.1: 28.187034188247715
    boundary.0: 0.026296988181035045
    boundary.1: 0.31264700788105426
  rmse_thigh: 0.34541594633284695
  safety_events: 4
  env_steps: 3040
  feasible: false
- number: 44
  params:
    lam.0: 10.463149179826612
    lam.1: 22.423652246260477
    eta.0: 4.945253325772444
    eta.1: 76.35735137441657
    boundary.0: 0.0455116708650227
    boundary.1: 0.11722923313917107
  rmse_thigh: 0.2352218023530412
  safety_events: 10
  env_steps: 3040
  feasible: false
- number: 45
  params:
    lam.0: 11.200522362140445
    lam.1: 15.900115866994737
    eta.0: 3.146467898918861
    eta.1: 37.148415632082106
    boundary.0: 0.023067940374841365
    boundary.1: 0.14472578577403306
  rmse_thigh: 0.11866586496270863
  safety_events: 10
  env_steps: 3040
  feasible: false
- number: 46
  params:
    lam.0: 13.052946747068072
    lam.1: 13.397146684200816
    eta.0: 12.018380362399464
    eta.1: 31.40602067474043
    boundary.0: 0.048916350130181
    boundary.1: 0.733034005483483
  rmse_thigh: 0.5248178550565193
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 47
  params:
    lam.0: 19.651949119112736
    lam.1: 49.254856760614175
    eta.0: 16.350065500411493
    eta.1: 85.35635458036585
    boundary.0: 0.039924784721807535
    boundary.1: 0.689266611042423
  rmse_thigh: 0.17188264571434755
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 48
  params:
    lam.0: 14.74533841988346
    lam.1: 7.963675669313285
    eta.0: 10.262648630035589
    eta.1: 49.21634323054399
    boundary.0: 0.04125969211095849
    boundary.1: 0.15233808587715675
  rmse_thigh: 0.40262785360057984
  safety_events: 6
  env_steps: 3040
  feasible: false
- number: 49
  params:
    lam.0: 14.007178401600806
    lam.1: 17.120911477931394
    eta.0: 6.29354742445318
    eta.1: 73.76641149186263
    boundary.0: 0.06283895908031614
    boundary.1: 0.11691153491541596
  rmse_thigh: 0.30504648843688725
  safety_events: 8
  env_steps: 3040
  feasible: false
- number: 50
  params:
    lam.0: 14.956633685510852
    lam.1: 32.85639174687908
    eta.0: 15.898671749516813
    eta.1: 46.20252139065485
    boundary.0: 0.04809430075382697
    boundary.1: 0.5888260484954568
  rmse_thigh: 0.2102883624954635
  safety_events: 3
  env_steps: 3040
  feasible: false
- number: 51
  params:
    lam.0: 20.838500616069705
    lam.1: 9.735971366939157
    eta.0: 4.898990005882254
    eta.1: 38.523983658094544
    boundary.0: 0.07087901763592717
    boundary.1: 0.220327563214179
  rmse_thigh: 0.3116006039640631
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 52
  params:
    lam.0: 16.478024533594027
    lam.1: 23.981155645177928
    eta.0: 6.532271252078127
    eta.1: 33.49958593648534
    boundary.0: 0.06117907604792088
    boundary.1: 0.1507656750117019
  rmse_thigh: 0.194584303832359
  safety_events: 6
  env_steps: 3040
  feasible: false
- number: 53
  params:
    lam.0: 7.488144022082614
    lam.1: 16.44400847820686
    eta.0: 4.68590440180113
    eta.1: 51.27598385424645
    boundary.0: 0.036496861236408676
    boundary.1: 0.1673662261414152
  rmse_thigh: 0.1281624934491618
  safety_events: 10
  env_steps: 3040
  feasible: false
- number: 54
  params:
    lam.0: 12.651267618109166
    lam.1: 23.67232900320992
    eta.0: 3.423807590624337
    eta.1: 35.76459795360937
    boundary.0: 0.031493165830628125
    boundary.1: 0.17294603785119653
  rmse_thigh: 0.08694548285186937
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 55
  params:
    lam.0: 21.499128050080685
    lam.1: 23.285641914647556
    eta.0: 2.9504681007826052
    eta.1: 29.193572312710607
    boundary.0: 0.027547598617025076
    boundary.1: 0.32748478728151065
  rmse_thigh: 0.2047885099886922
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 56
  params:
    lam.0: 12.490262166288254
    lam.1: 23.516757850762097
    eta.0: 10.369102847353602
    eta.1: 40.05446328095313
    boundary.0: 0.02779215135282237
    boundary.1: 0.4531338327799481
  rmse_thigh: 0.22433630936552343
  safety_events: 3
  env_steps: 3040
  feasible: false
- number: 57
  params:
    lam.0: 15.954610562626453
    lam.1: 19.63862964088949
    eta.0: 5.4898691034829845
    eta.1: 19.421881503446976
    boundary.0: 0.0467944866880111
    boundary.1: 0.42718261792057766
  rmse_thigh: 0.4178478423883706
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 58
  params:
    lam.0: 12.479718026755675
    lam.1: 15.4039461607675
    eta.0: 6.964480777664361
    eta.1: 24.851834636823995
    boundary.0: 0.03865500461510436
    boundary.1: 0.35829305030709413
  rmse_thigh: 0.31935524104798857
  safety_events: 4
  env_steps: 3040
  feasible: false
- number: 59
  params:
    lam.0: 17.350783858521275
    lam.1: 11.775492519464853
    eta.0: 6.914947524037674
    eta.1: 29.06581540036809
    boundary.0: 0.06281570987490559
    boundary.1: 0.3358535131352151
  rmse_thigh: 0.3377873017637502
  safety_events: 0
  env_steps: 3040
  feasible: true
