env_id: gaitgym/ProsthesisRig-v0
baseline: ik_playback
params:
  wn.0: 112.25328736265445
  wn.1: 86.6577239159559
  zeta: 1.029348762569836
defaults:
  wn.0: 60.0
  wn.1: 60.0
  zeta: 1.0
objective:
  metric: rmse_thigh
  unit: deg
  best: 0.18768499377709427
  defaults: 0.26493442625875885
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
  - belt_slip
  - rail_saturation
  - diverged
  speed_metric: null
  min_speed: null
  matched_to: null
space:
  wn.0:
    low: 10.0
    high: 300.0
    log: true
  wn.1:
    low: 10.0
    high: 300.0
    log: true
  zeta:
    low: 0.5
    high: 2.0
    log: false
budget:
  trials: 60
  episodes: 300
  env_steps: 182400
  wall_clock_s: 54.7
  sampler: optuna TPESampler(seed=0), constrained, the defaults as trial 0
command: gaitgym tune --env gaitgym/ProsthesisRig-v0 --policy ik_playback --trials
  60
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
    wn.0: 60.0
    wn.1: 60.0
    zeta: 1.0
  rmse_thigh: 0.26493442625875885
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 1
  params:
    wn.0: 64.6642271741456
    wn.1: 113.8731709216906
    zeta: 1.4041450641074658
  rmse_thigh: 0.16500582628482388
  safety_events: 7
  env_steps: 3040
  feasible: false
- number: 2
  params:
    wn.0: 63.80556092044456
    wn.1: 42.246380742484604
    zeta: 1.4688411695999841
  rmse_thigh: 0.4034706173819271
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 3
  params:
    wn.0: 44.29649570464295
    wn.1: 207.61410420015306
    zeta: 1.9454941407515438
  rmse_thigh: 0.16368189060681143
  safety_events: 10
  env_steps: 3040
  feasible: false
- number: 4
  params:
    wn.0: 36.84593803501099
    wn.1: 147.73176334293558
    zeta: 1.2933423796293568
  rmse_thigh: 0.162243797877448
  safety_events: 8
  env_steps: 3040
  feasible: false
- number: 5
  params:
    wn.0: 69.03521707993511
    wn.1: 232.92626764974415
    zeta: 0.6065540872968305
  rmse_thigh: 0.15808428999526808
  safety_events: 7
  env_steps: 3040
  feasible: false
- number: 6
  params:
    wn.0: 13.449326615130804
    wn.1: 10.711863369746426
    zeta: 1.748929768321907
  rmse_thigh: 2.093103161425277
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 7
  params:
    wn.0: 141.06909373551483
    wn.1: 192.8028441003345
    zeta: 1.967927513349146
  rmse_thigh: 0.21508915400816614
  safety_events: 10
  env_steps: 3040
  feasible: false
- number: 8
  params:
    wn.0: 151.5144665456538
    wn.1: 48.046413497514784
    zeta: 1.6707937644296833
  rmse_thigh: 0.34891031208532314
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 9
  params:
    wn.0: 14.952219652829971
    wn.1: 88.15378051369201
    zeta: 0.7150299311135696
  rmse_thigh: 0.0726376627464028
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 10
  params:
    wn.0: 97.36141161053705
    wn.1: 17.859352185515164
    zeta: 0.6377690323876202
  rmse_thigh: 2.618627405049886
  safety_events: 1
  env_steps: 3040
  feasible: false
- number: 11
  params:
    wn.0: 72.02941669671074
    wn.1: 36.33128850071046
    zeta: 1.4819836510354962
  rmse_thigh: 0.47152586966137966
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 12
  params:
    wn.0: 144.5283576884886
    wn.1: 47.85205064911858
    zeta: 1.060386952278549
  rmse_thigh: 0.35444707650504825
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 13
  params:
    wn.0: 156.46658339904056
    wn.1: 58.32914187807766
    zeta: 1.1277628622509153
  rmse_thigh: 0.2862480864757909
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 14
  params:
    wn.0: 293.5522532924684
    wn.1: 42.17781038528732
    zeta: 0.899357430717092
  rmse_thigh: 0.4238700308366231
  safety_events: 7
  env_steps: 3040
  feasible: false
- number: 15
  params:
    wn.0: 40.248256167403454
    wn.1: 20.45774782465367
    zeta: 0.9917604413358905
  rmse_thigh: 1.2669427641330286
  safety_events: 3
  env_steps: 3040
  feasible: false
- number: 16
  params:
    wn.0: 154.6365866563256
    wn.1: 91.551518797858
    zeta: 1.1516795342074937
  rmse_thigh: 0.19560903910732647
  safety_events: 3
  env_steps: 3040
  feasible: false
- number: 17
  params:
    wn.0: 19.740661249050067
    wn.1: 44.74626309433288
    zeta: 1.0589711945458726
  rmse_thigh: 0.24488788185114915
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 18
  params:
    wn.0: 42.61514548362377
    wn.1: 119.65181040431582
    zeta: 0.7081315077603856
  rmse_thigh: 0.1393679113680008
  safety_events: 3
  env_steps: 3040
  feasible: false
- number: 19
  params:
    wn.0: 192.23482265165532
    wn.1: 134.99733065847485
    zeta: 0.75503359813285
  rmse_thigh: 0.11057053052891345
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 20
  params:
    wn.0: 213.46110022158734
    wn.1: 21.619751882385117
    zeta: 1.010328243629429
  rmse_thigh: 1.2194197883647355
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 21
  params:
    wn.0: 91.30778005141548
    wn.1: 52.50215712297856
    zeta: 0.8555722728485663
  rmse_thigh: 0.32143064941711963
  safety_events: 2
  env_steps: 3040
  feasible: false
- number: 22
  params:
    wn.0: 228.82631416058138
    wn.1: 32.882360064834145
    zeta: 1.3455383913220877
  rmse_thigh: 0.5502383501364241
  safety_events: 8
  env_steps: 3040
  feasible: false
- number: 23
  params:
    wn.0: 49.714359945794996
    wn.1: 70.06800981667915
    zeta: 1.1970265043004666
  rmse_thigh: 0.23783642220057075
  safety_events: 4
  env_steps: 3040
  feasible: false
- number: 24
  params:
    wn.0: 127.620327105988
    wn.1: 17.52745305665596
    zeta: 1.226904297561707
  rmse_thigh: 3.01069196266345
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 25
  params:
    wn.0: 263.11431046628513
    wn.1: 73.18453630687425
    zeta: 0.6182120783158715
  rmse_thigh: 0.2182500739330761
  safety_events: 1
  env_steps: 3040
  feasible: false
- number: 26
  params:
    wn.0: 31.257104740985145
    wn.1: 110.59361262383243
    zeta: 1.0283456264607937
  rmse_thigh: 0.12247877253740644
  safety_events: 4
  env_steps: 3040
  feasible: false
- number: 27
  params:
    wn.0: 217.20062326644396
    wn.1: 80.6214844704277
    zeta: 0.8787363924118436
  rmse_thigh: 0.1978898651894482
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 28
  params:
    wn.0: 223.78473760817656
    wn.1: 64.3476827355666
    zeta: 0.8908029411904426
  rmse_thigh: 0.2537828117342463
  safety_events: 4
  env_steps: 3040
  feasible: false
- number: 29
  params:
    wn.0: 283.25422815510916
    wn.1: 222.2386363116666
    zeta: 0.9720562409971368
  rmse_thigh: 0.1493293697868501
  safety_events: 9
  env_steps: 3040
  feasible: false
- number: 30
  params:
    wn.0: 155.5058541299125
    wn.1: 32.042243075223176
    zeta: 0.8306711937766256
  rmse_thigh: 0.6449628795043851
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 31
  params:
    wn.0: 127.3958893111787
    wn.1: 49.92234815374529
    zeta: 1.063748756146197
  rmse_thigh: 0.32620008903547054
  safety_events: 4
  env_steps: 3040
  feasible: false
- number: 32
  params:
    wn.0: 213.96401685098522
    wn.1: 176.66374621034197
    zeta: 1.3471557532558538
  rmse_thigh: 0.16528002026539884
  safety_events: 9
  env_steps: 3040
  feasible: false
- number: 33
  params:
    wn.0: 246.39857638662602
    wn.1: 107.59115415960355
    zeta: 1.0160315267403117
  rmse_thigh: 0.15026908145377
  safety_events: 9
  env_steps: 3040
  feasible: false
- number: 34
  params:
    wn.0: 90.36304045495471
    wn.1: 173.7641541796242
    zeta: 1.1074372758258237
  rmse_thigh: 0.14396114499736914
  safety_events: 9
  env_steps: 3040
  feasible: false
- number: 35
  params:
    wn.0: 48.8804424018007
    wn.1: 68.07075099790731
    zeta: 1.0400206288319993
  rmse_thigh: 0.25173951859622307
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 36
  params:
    wn.0: 64.08702035935757
    wn.1: 67.93857669857167
    zeta: 0.9829464887409151
  rmse_thigh: 0.24949638205347818
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 37
  params:
    wn.0: 45.4797687104705
    wn.1: 57.95454516095702
    zeta: 0.9659124766744617
  rmse_thigh: 0.28100372592772144
  safety_events: 2
  env_steps: 3040
  feasible: false
- number: 38
  params:
    wn.0: 57.57918912811519
    wn.1: 43.62175686603016
    zeta: 0.7663179122878468
  rmse_thigh: 0.41520693150898247
  safety_events: 1
  env_steps: 3040
  feasible: false
- number: 39
  params:
    wn.0: 77.70523236945087
    wn.1: 89.83133829825053
    zeta: 0.8757418030041034
  rmse_thigh: 0.15467984323283862
  safety_events: 4
  env_steps: 3040
  feasible: false
- number: 40
  params:
    wn.0: 33.84586829913373
    wn.1: 86.22239305629655
    zeta: 0.8935170048606603
  rmse_thigh: 0.14553986445546938
  safety_events: 3
  env_steps: 3040
  feasible: false
- number: 41
  params:
    wn.0: 47.4840758275337
    wn.1: 46.64383803706691
    zeta: 1.213179509067395
  rmse_thigh: 0.3622114856857559
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 42
  params:
    wn.0: 100.92851698743641
    wn.1: 87.90888318184724
    zeta: 1.0992333278588913
  rmse_thigh: 0.20016608240153375
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 43
  params:
    wn.0: 54.92465659438412
    wn.1: 69.86407040209785
    zeta: 0.6776579006628299
  rmse_thigh: 0.20354486818284911
  safety_events: 2
  env_steps: 3040
  feasible: false
- number: 44
  params:
    wn.0: 69.4585310491424
    wn.1: 76.45368674516364
    zeta: 1.3273275571307668
  rmse_thigh: 0.22105567373247767
  safety_events: 4
  env_steps: 3040
  feasible: false
- number: 45
  params:
    wn.0: 93.38963312031362
    wn.1: 92.4111031294027
    zeta: 1.248132427316598
  rmse_thigh: 0.19598770920424377
  safety_events: 1
  env_steps: 3040
  feasible: false
- number: 46
  params:
    wn.0: 26.5022187706023
    wn.1: 57.051378370918876
    zeta: 0.9157275037969753
  rmse_thigh: 0.22388819122749187
  safety_events: 4
  env_steps: 3040
  feasible: false
- number: 47
  params:
    wn.0: 74.94828005207496
    wn.1: 116.69629606132284
    zeta: 0.7648792867328852
  rmse_thigh: 0.13421284206612455
  safety_events: 2
  env_steps: 3040
  feasible: false
- number: 48
  params:
    wn.0: 72.01053201878538
    wn.1: 65.9443826157355
    zeta: 0.9212361546222623
  rmse_thigh: 0.25509866538689413
  safety_events: 2
  env_steps: 3040
  feasible: false
- number: 49
  params:
    wn.0: 112.25328736265445
    wn.1: 86.6577239159559
    zeta: 1.029348762569836
  rmse_thigh: 0.18768499377709427
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 50
  params:
    wn.0: 109.09053827482012
    wn.1: 96.9526687251308
    zeta: 1.0980964254278804
  rmse_thigh: 0.1721456104487847
  safety_events: 2
  env_steps: 3040
  feasible: false
- number: 51
  params:
    wn.0: 138.9042229673006
    wn.1: 70.69865701001949
    zeta: 0.9961838644631594
  rmse_thigh: 0.23872949186643141
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 52
  params:
    wn.0: 227.01567283314355
    wn.1: 84.04099249788466
    zeta: 1.2136606780983767
  rmse_thigh: 0.22201996660416956
  safety_events: 8
  env_steps: 3040
  feasible: false
- number: 53
  params:
    wn.0: 104.28193408309424
    wn.1: 74.91742176990509
    zeta: 0.9827206722346546
  rmse_thigh: 0.22127491697984314
  safety_events: 2
  env_steps: 3040
  feasible: false
- number: 54
  params:
    wn.0: 155.47131717076843
    wn.1: 69.14215320726773
    zeta: 1.0072279206192558
  rmse_thigh: 0.2401897568709221
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 55
  params:
    wn.0: 196.93512077729778
    wn.1: 70.71229485992069
    zeta: 0.6850989098008462
  rmse_thigh: 0.22073829290360863
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 56
  params:
    wn.0: 248.13006577581547
    wn.1: 82.5356833422613
    zeta: 0.7455139689351713
  rmse_thigh: 0.1994459706530205
  safety_events: 1
  env_steps: 3040
  feasible: false
- number: 57
  params:
    wn.0: 182.1596333684376
    wn.1: 85.64893320603886
    zeta: 0.8282094948138107
  rmse_thigh: 0.19504176492908398
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 58
  params:
    wn.0: 169.58329037748544
    wn.1: 71.07897098872606
    zeta: 0.603398104866169
  rmse_thigh: 0.22432092480064006
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 59
  params:
    wn.0: 154.21752342733325
    wn.1: 70.29389841952643
    zeta: 0.5601277430888425
  rmse_thigh: 0.22723845185018074
  safety_events: 0
  env_steps: 3040
  feasible: true
