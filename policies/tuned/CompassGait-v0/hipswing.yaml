env_id: gaitgym/CompassGait-v0
baseline: hipswing
params:
  P: 0.13086779642077978
  D: 0.13425070730441624
  q3ref: 0.6562520523756002
defaults:
  P: 0.2
  D: 0.1
  q3ref: 0.4
objective:
  metric: cost_of_transport
  unit: '1'
  best: 0.030080798006438224
  defaults: 0.04464745051277408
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
  - fall
  - stall
  - diverged
  speed_metric: mean_speed
  min_speed: 0.1611262483697085
  matched_to:
    policy: pretrained
    speed: 0.1611262483697085
    cost_of_transport: 0.03286958998752091
space:
  P:
    low: 0.02
    high: 2.0
    log: true
  D:
    low: 0.01
    high: 1.0
    log: true
  q3ref:
    low: 0.2
    high: 0.8
    log: false
budget:
  trials: 60
  episodes: 300
  env_steps: 216195
  wall_clock_s: 779.9
  sampler: optuna TPESampler(seed=0), constrained, the defaults as trial 0
command: gaitgym tune --env gaitgym/CompassGait-v0 --policy hipswing --trials 60 --match-speed
  pretrained
versions:
  cpus: 2
  gaitgym: 0.1.0
  numpy: 2.4.6
  mujoco: 4.2.0
  git_commit: 331339fc49ee99d2998e2490b9e50123f1caee1e
  git_dirty: false
trials:
- number: 0
  params:
    P: 0.2
    D: 0.1
    q3ref: 0.4
  cost_of_transport: 0.04464745051277408
  safety_events: 0
  env_steps: 4699
  speed: 0.17231295000158622
  feasible: true
- number: 1
  params:
    P: 0.25041307629998927
    D: 0.269388301928541
    q3ref: 0.5616580256429864
  cost_of_transport: 0.04312136190412667
  safety_events: 0
  env_steps: 4406
  speed: 0.169252036335419
  feasible: true
- number: 2
  params:
    P: 0.2459214221465141
    D: 0.07035737028722146
    q3ref: 0.5875364678399937
  cost_of_transport: 0.10661153351527819
  safety_events: 0
  env_steps: 4975
  speed: 0.16407341930315794
  feasible: true
- number: 3
  params:
    P: 0.1500390888724024
    D: 0.6074996073425692
    q3ref: 0.7781976563006177
  cost_of_transport: 0.017329494890338682
  safety_events: 5
  env_steps: 441
  speed: 0.29120122268680637
  feasible: false
- number: 4
  params:
    P: 0.11692652243286825
    D: 0.3832216850492786
    q3ref: 0.5173369518517428
  cost_of_transport: 0.01603056605523173
  safety_events: 5
  env_steps: 442
  speed: 0.2905593949501018
  feasible: false
- number: 5
  params:
    P: 0.2736019055945383
    D: 0.70989362574059
    q3ref: 0.24262163491873218
  cost_of_transport: 0.012345951259908864
  safety_events: 5
  env_steps: 452
  speed: 0.2841301149988274
  feasible: false
- number: 6
  params:
    P: 0.029873671088396912
    D: 0.01097581541938016
    q3ref: 0.699571907328763
  cost_of_transport: 0.01781966545489601
  safety_events: 0
  env_steps: 5451
  speed: 0.14072412920753385
  feasible: false
- number: 7
  params:
    P: 0.7200182385823213
    D: 0.5495716186411617
    q3ref: 0.7871710053396586
  cost_of_transport: 0.1612539671649887
  safety_events: 0
  env_steps: 6283
  speed: 0.19272563381843746
  feasible: true
- number: 8
  params:
    P: 0.7931350163542015
    D: 0.08374496868436809
    q3ref: 0.6683175057718733
  cost_of_transport: 1.7048008272537092
  safety_events: 5
  env_steps: 572
  speed: 0.055515327999242504
  feasible: false
- number: 9
  params:
    P: 0.03448092019848458
    D: 0.19047678084282033
    q3ref: 0.28601197244542786
  cost_of_transport: 0.008245124192576784
  safety_events: 5
  env_steps: 452
  speed: 0.28413011499882745
  feasible: false
- number: 10
  params:
    P: 1.7558186923842423
    D: 0.03337869053043861
    q3ref: 0.4009249617036238
  cost_of_transport: 1.1606887408542264
  safety_events: 5
  env_steps: 516
  speed: 0.10657038124953636
  feasible: false
- number: 11
  params:
    P: 0.35934570963204315
    D: 0.10036547512674113
    q3ref: 0.29597648117684205
  cost_of_transport: 0.07712322674090197
  safety_events: 0
  env_steps: 4920
  speed: 0.19765246285372143
  feasible: true
- number: 12
  params:
    P: 0.06395385792995943
    D: 0.037938616276879306
    q3ref: 0.36212840156635656
  cost_of_transport: 0.01242758634330978
  safety_events: 0
  env_steps: 4970
  speed: 0.1342431626133686
  feasible: false
- number: 13
  params:
    P: 0.3352192230368053
    D: 0.23900249768485574
    q3ref: 0.4541685129361483
  cost_of_transport: 0.06457050827716118
  safety_events: 0
  env_steps: 4119
  speed: 0.18386056118672928
  feasible: true
- number: 14
  params:
    P: 1.4306330052190004
    D: 0.31885636120000044
    q3ref: 0.600158340637156
  cost_of_transport: 1.083649651015251
  safety_events: 5
  env_steps: 1205
  speed: 0.06296993705570833
  feasible: false
- number: 15
  params:
    P: 0.20547704158866656
    D: 0.011524446250512672
    q3ref: 0.29735928154713037
  cost_of_transport: 0.06486265544149444
  safety_events: 0
  env_steps: 5128
  speed: 0.17387119372476506
  feasible: true
- number: 16
  params:
    P: 0.45210641511881117
    D: 0.08869335672698983
    q3ref: 0.4051275208331444
  cost_of_transport: 0.31764183964737214
  safety_events: 5
  env_steps: 1633
  speed: 0.07298762241716421
  feasible: false
- number: 17
  params:
    P: 0.04122412637203977
    D: 0.1889763780022055
    q3ref: 0.7098616513625445
  cost_of_transport: 0.013333723664721278
  safety_events: 5
  env_steps: 557
  speed: 0.2536209318224548
  feasible: false
- number: 18
  params:
    P: 0.5043143432695667
    D: 0.25849683220305963
    q3ref: 0.20391499758837658
  cost_of_transport: 0.0592397218449876
  safety_events: 0
  env_steps: 3388
  speed: 0.1593163681299965
  feasible: false
- number: 19
  params:
    P: 0.11786401426763517
    D: 0.09949980496392304
    q3ref: 0.5004321080389411
  cost_of_transport: 0.024387290044246026
  safety_events: 0
  env_steps: 4797
  speed: 0.15466929736132426
  feasible: false
- number: 20
  params:
    P: 0.0912259866636984
    D: 0.3819571259550941
    q3ref: 0.24488900812845055
  cost_of_transport: 0.010508756354856623
  safety_events: 5
  env_steps: 457
  speed: 0.2810210119677458
  feasible: false
- number: 21
  params:
    P: 0.5143220169128487
    D: 0.5083616907914104
    q3ref: 0.3775114859664885
  cost_of_transport: 0.054112745992408305
  safety_events: 0
  env_steps: 3289
  speed: 0.1553000434415295
  feasible: false
- number: 22
  params:
    P: 0.2892325665977479
    D: 0.2803377954585071
    q3ref: 0.43665132452570166
  cost_of_transport: 0.04232317404766493
  safety_events: 0
  env_steps: 3996
  speed: 0.1598478887122497
  feasible: false
- number: 23
  params:
    P: 0.3984842403948546
    D: 0.7727115396146603
    q3ref: 0.48661526295687874
  cost_of_transport: 0.020340132801648664
  safety_events: 5
  env_steps: 544
  speed: 0.2647154836627022
  feasible: false
- number: 24
  params:
    P: 0.48565385211540973
    D: 0.15708725787289046
    q3ref: 0.5041900240712909
  cost_of_transport: 0.1577038998462921
  safety_events: 0
  env_steps: 4828
  speed: 0.19957560182432105
  feasible: true
- number: 25
  params:
    P: 0.14222274937033422
    D: 0.15214833409221926
    q3ref: 0.4366811095925658
  cost_of_transport: 0.022185274610329625
  safety_events: 0
  env_steps: 4387
  speed: 0.14144329139740958
  feasible: false
- number: 26
  params:
    P: 0.45990632009297894
    D: 0.050985784911043816
    q3ref: 0.5451927530197409
  cost_of_transport: 264388.9776161732
  safety_events: 5
  env_steps: 790
  speed: -0.010558867212321589
  feasible: false
- number: 27
  params:
    P: 0.25749486746975037
    D: 0.20571375361406855
    q3ref: 0.6740009817771521
  cost_of_transport: 0.06914707011499564
  safety_events: 0
  env_steps: 4805
  speed: 0.19434590684142908
  feasible: true
- number: 28
  params:
    P: 0.26897973848995976
    D: 0.13261104613581592
    q3ref: 0.4381793429883605
  cost_of_transport: 0.06450992625120536
  safety_events: 0
  env_steps: 4595
  speed: 0.18597496287556253
  feasible: true
- number: 29
  params:
    P: 0.07088600553763745
    D: 0.09254794975811334
    q3ref: 0.5933107904764979
  cost_of_transport: 0.013174021160089349
  safety_events: 0
  env_steps: 4917
  speed: 0.1362101724444192
  feasible: false
- number: 30
  params:
    P: 0.7355631044630732
    D: 0.05344128610644549
    q3ref: 0.37008772301720094
  cost_of_transport: 312300.09093504195
  safety_events: 5
  env_steps: 725
  speed: -0.004383521520736281
  feasible: false
- number: 31
  params:
    P: 0.24338620138912445
    D: 0.15735187404061046
    q3ref: 0.5402964615571385
  cost_of_transport: 0.0631408269994875
  safety_events: 0
  env_steps: 4601
  speed: 0.18758359387517148
  feasible: true
- number: 32
  params:
    P: 0.2856803562819346
    D: 0.1556590587813914
    q3ref: 0.5684508820929803
  cost_of_transport: 0.08199097667443109
  safety_events: 0
  env_steps: 4555
  speed: 0.19772346612407216
  feasible: true
- number: 33
  params:
    P: 0.16343208083365204
    D: 0.1828909767347061
    q3ref: 0.6055455656990694
  cost_of_transport: 0.03151691022940969
  safety_events: 0
  env_steps: 4696
  speed: 0.16241087850511363
  feasible: true
- number: 34
  params:
    P: 0.14267538850370842
    D: 0.32433678713958847
    q3ref: 0.6489512946209088
  cost_of_transport: 0.01831250447019739
  safety_events: 4
  env_steps: 1589
  speed: 0.18693973215650006
  feasible: false
- number: 35
  params:
    P: 0.711555844596498
    D: 0.13624598126039314
    q3ref: 0.5823131135242106
  cost_of_transport: 326466.8865017875
  safety_events: 5
  env_steps: 871
  speed: -0.011974708284539252
  feasible: false
- number: 36
  params:
    P: 0.21445320003090024
    D: 0.838018180686147
    q3ref: 0.5653483101364014
  cost_of_transport: 0.016559414573462293
  safety_events: 5
  env_steps: 448
  speed: 0.28666742344294305
  feasible: false
- number: 37
  params:
    P: 0.19600916160884893
    D: 0.14144728763485287
    q3ref: 0.4924861073979099
  cost_of_transport: 0.04333454733587651
  safety_events: 0
  env_steps: 4600
  speed: 0.17188384354998423
  feasible: true
- number: 38
  params:
    P: 0.14438178873326227
    D: 0.1689028212609856
    q3ref: 0.5589172782309683
  cost_of_transport: 0.025617941091519724
  safety_events: 0
  env_steps: 4622
  speed: 0.1523819761072212
  feasible: false
- number: 39
  params:
    P: 0.13102076692149103
    D: 0.14986308701672674
    q3ref: 0.3636193839555866
  cost_of_transport: 0.017484409978403732
  safety_events: 0
  env_steps: 4179
  speed: 0.12380821175271817
  feasible: false
- number: 40
  params:
    P: 0.08468152646898354
    D: 0.09804458885865391
    q3ref: 0.4346916172395146
  cost_of_transport: 0.01318882738196355
  safety_events: 0
  env_steps: 4643
  speed: 0.1275790856633243
  feasible: false
- number: 41
  params:
    P: 0.17926755649807183
    D: 0.17693983247582126
    q3ref: 0.5042685818393147
  cost_of_transport: 0.031941766327254505
  safety_events: 0
  env_steps: 4500
  speed: 0.15853938824961825
  feasible: false
- number: 42
  params:
    P: 0.18367098889008424
    D: 0.10051990048198967
    q3ref: 0.5544139548092033
  cost_of_transport: 0.053525951845200016
  safety_events: 0
  env_steps: 4804
  speed: 0.18355039736165596
  feasible: true
- number: 43
  params:
    P: 0.16425357924822345
    D: 0.0627277086644181
    q3ref: 0.5434404106277088
  cost_of_transport: 0.05598892433900778
  safety_events: 0
  env_steps: 5038
  speed: 0.17839612933206028
  feasible: true
- number: 44
  params:
    P: 0.13086779642077978
    D: 0.13425070730441624
    q3ref: 0.6562520523756002
  cost_of_transport: 0.030080798006438224
  safety_events: 0
  env_steps: 4946
  speed: 0.1646241180785547
  feasible: true
- number: 45
  params:
    P: 0.14098074242525074
    D: 0.13360754545522593
    q3ref: 0.7063277340575093
  cost_of_transport: 0.03717149882238826
  safety_events: 0
  env_steps: 5049
  speed: 0.17285809330255947
  feasible: true
- number: 46
  params:
    P: 0.15636625712356206
    D: 0.12844892723588996
    q3ref: 0.6459058820983477
  cost_of_transport: 0.04174556543959901
  safety_events: 0
  env_steps: 4950
  speed: 0.17616386763615205
  feasible: true
- number: 47
  params:
    P: 0.16870987701148957
    D: 0.156619659999106
    q3ref: 0.6878350004923702
  cost_of_transport: 0.04297548008742045
  safety_events: 0
  env_steps: 4964
  speed: 0.17714082390509825
  feasible: true
- number: 48
  params:
    P: 0.10669410140169013
    D: 0.12717852526406973
    q3ref: 0.7350258816135947
  cost_of_transport: 0.025056848996032072
  safety_events: 0
  env_steps: 5091
  speed: 0.15917836937146504
  feasible: false
- number: 49
  params:
    P: 0.0789706706122465
    D: 0.23544840815906257
    q3ref: 0.6070486449343577
  cost_of_transport: 0.014183860771487181
  safety_events: 5
  env_steps: 584
  speed: 0.25064035695752
  feasible: false
- number: 50
  params:
    P: 0.15227083160148377
    D: 0.16718609386038688
    q3ref: 0.6378113002544374
  cost_of_transport: 0.031717280166453345
  safety_events: 0
  env_steps: 4797
  speed: 0.16505836800068874
  feasible: true
- number: 51
  params:
    P: 0.055757693685773525
    D: 0.12107438169720734
    q3ref: 0.6622769605128273
  cost_of_transport: 0.009849644721254776
  safety_events: 0
  env_steps: 4692
  speed: 0.11537401077306633
  feasible: false
- number: 52
  params:
    P: 0.16161757914986274
    D: 0.1808005774658614
    q3ref: 0.633366807926622
  cost_of_transport: 0.03243625095471938
  safety_events: 0
  env_steps: 4791
  speed: 0.16376284118718673
  feasible: true
- number: 53
  params:
    P: 0.2164034649496088
    D: 0.11128791884030542
    q3ref: 0.6316799917500818
  cost_of_transport: 0.07367542012635706
  safety_events: 0
  env_steps: 4845
  speed: 0.18847653093110375
  feasible: true
- number: 54
  params:
    P: 0.10867397019235082
    D: 0.16290474338828043
    q3ref: 0.617551565557649
  cost_of_transport: 0.018852363115820916
  safety_events: 0
  env_steps: 4679
  speed: 0.14085606607088014
  feasible: false
- number: 55
  params:
    P: 0.1153881379944202
    D: 0.18985051286985472
    q3ref: 0.6839529762597547
  cost_of_transport: 0.020754787104189997
  safety_events: 0
  env_steps: 4724
  speed: 0.14341949026121853
  feasible: false
- number: 56
  params:
    P: 0.191771156610243
    D: 0.10564719253259451
    q3ref: 0.7246487913175389
  cost_of_transport: 0.09175761198482132
  safety_events: 0
  env_steps: 5155
  speed: 0.1752490273899009
  feasible: true
- number: 57
  params:
    P: 0.12668542825630155
    D: 0.08907367526443595
    q3ref: 0.7111442188371959
  cost_of_transport: 0.04414633687302677
  safety_events: 0
  env_steps: 5200
  speed: 0.17597926315563822
  feasible: true
- number: 58
  params:
    P: 0.1364057048719588
    D: 0.0821222630556999
    q3ref: 0.6442988339461324
  cost_of_transport: 0.04708220353706113
  safety_events: 0
  env_steps: 5102
  speed: 0.17818833426322717
  feasible: true
- number: 59
  params:
    P: 0.20236028607119907
    D: 0.22398348904471116
    q3ref: 0.645593329453369
  cost_of_transport: 0.040145603291383836
  safety_events: 0
  env_steps: 4741
  speed: 0.17074167671831036
  feasible: true
