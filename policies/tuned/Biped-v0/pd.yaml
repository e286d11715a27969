env_id: gaitgym/Biped-v0
baseline: pd
params:
  kp: 0.006826516308861941
  kd: 0.03798110644459547
defaults:
  kp: 0.3
  kd: 0.03
objective:
  metric: cost_of_transport
  unit: '1'
  best: 0.8937487766144848
  defaults: 1.0408021135129297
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
  - diverged
  speed_metric: mean_speed
  min_speed: 0.06302047554345121
  matched_to:
    policy: pretrained
    speed: 0.06302047554345121
    cost_of_transport: 0.9086950032787999
space:
  kp:
    low: 0.0
    high: 1.0
    log: false
  kd:
    low: 0.0
    high: 0.2
    log: false
budget:
  trials: 60
  episodes: 300
  env_steps: 348592
  wall_clock_s: 178.5
  sampler: optuna TPESampler(seed=0), constrained, the defaults as trial 0
command: gaitgym tune --env gaitgym/Biped-v0 --policy pd --trials 60 --match-speed
  pretrained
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
    kp: 0.3
    kd: 0.03
  cost_of_transport: 1.0408021135129297
  safety_events: 0
  env_steps: 5850
  speed: 0.05693132689748072
  feasible: false
- number: 1
  params:
    kp: 0.5488135039273248
    kd: 0.1430378732744839
  cost_of_transport: 7.452809795923379
  safety_events: 0
  env_steps: 5850
  speed: 0.054142357280811126
  feasible: false
- number: 2
  params:
    kp: 0.6027633760716439
    kd: 0.10897663659937938
  cost_of_transport: 3.691190270619417
  safety_events: 0
  env_steps: 5850
  speed: 0.05610204549114791
  feasible: false
- number: 3
  params:
    kp: 0.4236547993389047
    kd: 0.12917882261333122
  cost_of_transport: 5.349754397226586
  safety_events: 0
  env_steps: 5850
  speed: 0.057163834978765385
  feasible: false
- number: 4
  params:
    kp: 0.4375872112626925
    kd: 0.17835460015641597
  cost_of_transport: 11.113305909463655
  safety_events: 0
  env_steps: 5850
  speed: 0.053954366320475525
  feasible: false
- number: 5
  params:
    kp: 0.9636627605010293
    kd: 0.07668830376515555
  cost_of_transport: 2.3938968285354245
  safety_events: 0
  env_steps: 5850
  speed: 0.05142230904504515
  feasible: false
- number: 6
  params:
    kp: 0.7917250380826646
    kd: 0.1057789839505809
  cost_of_transport: 4.164374972545372
  safety_events: 0
  env_steps: 5850
  speed: 0.051708369577157076
  feasible: false
- number: 7
  params:
    kp: 0.5680445610939323
    kd: 0.18511932765853223
  cost_of_transport: 15.357015233458583
  safety_events: 0
  env_steps: 5850
  speed: 0.04436310350009144
  feasible: false
- number: 8
  params:
    kp: 0.07103605819788694
    kd: 0.017425859940308142
  cost_of_transport: 0.9641913792407873
  safety_events: 0
  env_steps: 5850
  speed: 0.05648418411748447
  feasible: false
- number: 9
  params:
    kp: 0.02021839744032572
    kd: 0.1665239691095876
  cost_of_transport: 8.576211247191294
  safety_events: 0
  env_steps: 5850
  speed: 0.05816631086423325
  feasible: false
- number: 10
  params:
    kp: 0.11880339997584619
    kd: 0.14379051326593367
  cost_of_transport: 6.466008884252339
  safety_events: 0
  env_steps: 5850
  speed: 0.06116735197333119
  feasible: false
- number: 11
  params:
    kp: 0.006415884801379015
    kd: 0.17285092880228917
  cost_of_transport: 8.374455357989083
  safety_events: 0
  env_steps: 5850
  speed: 0.06369330047585962
  feasible: true
- number: 12
  params:
    kp: 0.13768932004069306
    kd: 0.1178023114614624
  cost_of_transport: 3.7600481089376587
  safety_events: 0
  env_steps: 5850
  speed: 0.05947271201030398
  feasible: false
- number: 13
  params:
    kp: 0.16252406034164907
    kd: 0.19301989946998674
  cost_of_transport: 12.581738227238697
  safety_events: 0
  env_steps: 5850
  speed: 0.05194195545351908
  feasible: false
- number: 14
  params:
    kp: 0.29369437826032785
    kd: 0.15578270553261248
  cost_of_transport: 8.007197954475961
  safety_events: 0
  env_steps: 5850
  speed: 0.05821669707018856
  feasible: false
- number: 15
  params:
    kp: 0.07377327959566599
    kd: 0.09462095494616284
  cost_of_transport: 2.045249645967561
  safety_events: 0
  env_steps: 5850
  speed: 0.06276531198059042
  feasible: false
- number: 16
  params:
    kp: 0.051703104590492335
    kd: 0.060331205784784445
  cost_of_transport: 1.027224799827366
  safety_events: 0
  env_steps: 5850
  speed: 0.06351469738633178
  feasible: true
- number: 17
  params:
    kp: 0.1526469845373719
    kd: 0.049731238547874125
  cost_of_transport: 0.9501171538800438
  safety_events: 0
  env_steps: 5850
  speed: 0.06477620589557068
  feasible: true
- number: 18
  params:
    kp: 0.19875266691305526
    kd: 0.05264207341799328
  cost_of_transport: 0.9900037562471369
  safety_events: 0
  env_steps: 5850
  speed: 0.06338962546957091
  feasible: true
- number: 19
  params:
    kp: 0.2686610713032877
    kd: 0.07485932609061863
  cost_of_transport: 1.4227746099771486
  safety_events: 0
  env_steps: 5850
  speed: 0.06199597714158957
  feasible: false
- number: 20
  params:
    kp: 0.7839299330608569
    kd: 0.017341403899295046
  cost_of_transport: 2.459310255568341
  safety_events: 0
  env_steps: 5850
  speed: 0.04021646963594283
  feasible: false
- number: 21
  params:
    kp: 0.052766061676793714
    kd: 0.05451294395577476
  cost_of_transport: 0.9465671052454224
  safety_events: 0
  env_steps: 5850
  speed: 0.06472408046601277
  feasible: true
- number: 22
  params:
    kp: 0.23272638018871647
    kd: 0.048392326454768084
  cost_of_transport: 0.9804974811972549
  safety_events: 0
  env_steps: 5850
  speed: 0.06274697187160072
  feasible: false
- number: 23
  params:
    kp: 0.006826516308861941
    kd: 0.03798110644459547
  cost_of_transport: 0.8937487766144848
  safety_events: 0
  env_steps: 5850
  speed: 0.06403001028138243
  feasible: true
- number: 24
  params:
    kp: 0.9374999845047173
    kd: 0.16916702560066954
  cost_of_transport: 19.806824370711965
  safety_events: 1
  env_steps: 5307
  speed: 0.03548121989393288
  feasible: false
- number: 25
  params:
    kp: 0.20685496141420723
    kd: 0.014132613205587313
  cost_of_transport: 1.020718873181866
  safety_events: 0
  env_steps: 5850
  speed: 0.0552260884857033
  feasible: false
- number: 26
  params:
    kp: 0.516030423295893
    kd: 0.07512342002736552
  cost_of_transport: 1.497956920350538
  safety_events: 0
  env_steps: 5850
  speed: 0.062344660683854615
  feasible: false
- number: 27
  params:
    kp: 0.006379056342532151
    kd: 0.04074628848816147
  cost_of_transport: 0.9128076989517451
  safety_events: 0
  env_steps: 5850
  speed: 0.0641944370305607
  feasible: true
- number: 28
  params:
    kp: 0.15308400111681658
    kd: 0.028909837404689893
  cost_of_transport: 0.9410006146445099
  safety_events: 0
  env_steps: 5850
  speed: 0.059968351521239284
  feasible: false
- number: 29
  params:
    kp: 0.3485092015883425
    kd: 0.03620518107876633
  cost_of_transport: 1.0289062756313292
  safety_events: 0
  env_steps: 5850
  speed: 0.059384606393117045
  feasible: false
- number: 30
  params:
    kp: 0.36598449226660273
    kd: 0.007531025627677948
  cost_of_transport: 2.211351365107278
  safety_events: 1
  env_steps: 4975
  speed: 0.039680297216044845
  feasible: false
- number: 31
  params:
    kp: 0.1836127592011992
    kd: 0.08716214999670877
  cost_of_transport: 1.8313285427028678
  safety_events: 0
  env_steps: 5850
  speed: 0.062385998352772275
  feasible: false
- number: 32
  params:
    kp: 7.930555606249206e-05
    kd: 0.07242741010625559
  cost_of_transport: 1.3862958619144479
  safety_events: 0
  env_steps: 5850
  speed: 0.060102290088468804
  feasible: false
- number: 33
  params:
    kp: 0.3343602418530049
    kd: 0.061924361415288176
  cost_of_transport: 1.1845595334795385
  safety_events: 0
  env_steps: 5850
  speed: 0.06462099791195627
  feasible: true
- number: 34
  params:
    kp: 0.07072178093089128
    kd: 0.03255996813566552
  cost_of_transport: 0.9147146370095642
  safety_events: 0
  env_steps: 5850
  speed: 0.061298992304821984
  feasible: false
- number: 35
  params:
    kp: 0.11848318607440628
    kd: 0.05533442385687673
  cost_of_transport: 0.9772493936579958
  safety_events: 0
  env_steps: 5850
  speed: 0.06374344742689411
  feasible: true
- number: 36
  params:
    kp: 0.004090758444473076
    kd: 0.03918927644467503
  cost_of_transport: 0.8968519209464777
  safety_events: 0
  env_steps: 5850
  speed: 0.06450355107768709
  feasible: true
- number: 37
  params:
    kp: 0.006875092236120123
    kd: 0.028245999186770957
  cost_of_transport: 0.8996718046721159
  safety_events: 0
  env_steps: 5850
  speed: 0.0622052976838266
  feasible: false
- number: 38
  params:
    kp: 0.11321964938480214
    kd: 0.00811834052790815
  cost_of_transport: 0.9947528841085014
  safety_events: 0
  env_steps: 5850
  speed: 0.05589515879057909
  feasible: false
- number: 39
  params:
    kp: 0.0705034712763157
    kd: 0.04599073072555628
  cost_of_transport: 0.9309447869617078
  safety_events: 0
  env_steps: 5850
  speed: 0.06444423179797182
  feasible: true
- number: 40
  params:
    kp: 0.0022847992641505535
    kd: 0.0037069318065053244
  cost_of_transport: 0.9951052319327929
  safety_events: 0
  env_steps: 5850
  speed: 0.05654688485371333
  feasible: false
- number: 41
  params:
    kp: 0.1415153201517276
    kd: 0.07134556948814041
  cost_of_transport: 1.2958534443019043
  safety_events: 0
  env_steps: 5850
  speed: 0.06102210677285275
  feasible: false
- number: 42
  params:
    kp: 0.043564085706843274
    kd: 0.049566639211428336
  cost_of_transport: 0.9657547676282789
  safety_events: 0
  env_steps: 5850
  speed: 0.06409399282765774
  feasible: true
- number: 43
  params:
    kp: 0.9031172697875054
    kd: 0.1529437430943915
  cost_of_transport: 12.153225183142336
  safety_events: 0
  env_steps: 5850
  speed: 0.041814029741055234
  feasible: false
- number: 44
  params:
    kp: 0.07979467933365286
    kd: 0.07054941900931107
  cost_of_transport: 1.3047938509672194
  safety_events: 0
  env_steps: 5850
  speed: 0.06061192052882568
  feasible: false
- number: 45
  params:
    kp: 0.014914832152192343
    kd: 0.0997018980575151
  cost_of_transport: 2.1171388545694625
  safety_events: 0
  env_steps: 5850
  speed: 0.06384363735811405
  feasible: true
- number: 46
  params:
    kp: 0.09889312600924394
    kd: 0.04486163373334536
  cost_of_transport: 0.9495259452215997
  safety_events: 0
  env_steps: 5850
  speed: 0.06433205917588501
  feasible: true
- number: 47
  params:
    kp: 0.7505903737440538
    kd: 0.03313255405877717
  cost_of_transport: 1.6956213518445502
  safety_events: 1
  env_steps: 4860
  speed: 0.05038216730489821
  feasible: false
- number: 48
  params:
    kp: 0.24193284601487927
    kd: 0.06280911122794472
  cost_of_transport: 1.1649286452460383
  safety_events: 0
  env_steps: 5850
  speed: 0.06136927528863201
  feasible: false
- number: 49
  params:
    kp: 0.2844233849951878
    kd: 0.020606955077746923
  cost_of_transport: 1.0229914907020143
  safety_events: 0
  env_steps: 5850
  speed: 0.05581004534811629
  feasible: false
- number: 50
  params:
    kp: 0.6538890380697486
    kd: 0.05110164070257408
  cost_of_transport: 1.2660187337633215
  safety_events: 0
  env_steps: 5850
  speed: 0.05937904995493376
  feasible: false
- number: 51
  params:
    kp: 0.10731934808467199
    kd: 0.04123764257222877
  cost_of_transport: 0.9405424298396671
  safety_events: 0
  env_steps: 5850
  speed: 0.06322634913842543
  feasible: true
- number: 52
  params:
    kp: 0.2605325067498968
    kd: 0.10089193277125756
  cost_of_transport: 2.7442554368028493
  safety_events: 0
  env_steps: 5850
  speed: 0.060654435547250994
  feasible: false
- number: 53
  params:
    kp: 0.04306644666867065
    kd: 0.03963543398780763
  cost_of_transport: 0.920668585460841
  safety_events: 0
  env_steps: 5850
  speed: 0.06306072663427105
  feasible: true
- number: 54
  params:
    kp: 0.2276761456789692
    kd: 0.034390451496681976
  cost_of_transport: 1.0071907689058086
  safety_events: 0
  env_steps: 5850
  speed: 0.058358967543556725
  feasible: false
- number: 55
  params:
    kp: 0.3569853811477411
    kd: 0.0889399244269382
  cost_of_transport: 1.9684268052121525
  safety_events: 0
  env_steps: 5850
  speed: 0.062359767104566255
  feasible: false
- number: 56
  params:
    kp: 0.06206119209390551
    kd: 0.040427936657747944
  cost_of_transport: 0.9199298032251777
  safety_events: 0
  env_steps: 5850
  speed: 0.06294290057557948
  feasible: false
- number: 57
  params:
    kp: 0.05662498002544854
    kd: 0.004620814340671152
  cost_of_transport: 0.9942803946365008
  safety_events: 0
  env_steps: 5850
  speed: 0.05602410863417658
  feasible: false
- number: 58
  params:
    kp: 0.12204071371731785
    kd: 0.08800271585639356
  cost_of_transport: 1.809142154512576
  safety_events: 0
  env_steps: 5850
  speed: 0.062244062463615066
  feasible: false
- number: 59
  params:
    kp: 0.003642456451905099
    kd: 0.06017803853824643
  cost_of_transport: 0.9875322739151763
  safety_events: 0
  env_steps: 5850
  speed: 0.06407525615972462
  feasible: true
