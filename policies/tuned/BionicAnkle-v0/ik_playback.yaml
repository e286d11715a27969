env_id: gaitgym/BionicAnkle-v0
baseline: ik_playback
params:
  wn: 323.10720481898477
  zeta: 0.49249052943869515
defaults:
  wn: 100.0
  zeta: 0.8
objective:
  metric: rmse_worst_axis
  unit: deg
  best: 0.08945615779407243
  defaults: 0.42853347726244995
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
  wall_clock_s: 152.7
  sampler: optuna TPESampler(seed=0), constrained, the defaults as trial 0
command: gaitgym tune --env gaitgym/BionicAnkle-v0 --policy ik_playback --trials 60
versions:
  cpus: 2
  gaitgym: 0.1.0
  numpy: 2.4.6
  mujoco: 4.2.0
  git_commit: 9968114ab6b97720296e51cb1af7af0ce7829ea5
  git_dirty: false
trials:
- number: 0
  params:
    wn: 100.0
    zeta: 0.8
  rmse_worst_axis: 0.42853347726244995
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 1
  params:
    wn: 117.01414134690255
    zeta: 1.5158219228331131
  rmse_worst_axis: 0.32164644030419864
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 2
  params:
    wn: 139.20570522983598
    zeta: 1.2263014110947246
  rmse_worst_axis: 0.243898221630517
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 3
  params:
    wn: 78.21210768011505
    zeta: 1.3980199922133154
  rmse_worst_axis: 0.6556696812420791
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 4
  params:
    wn: 81.79950311152078
    zeta: 1.8160141013295357
  rmse_worst_axis: 0.5934579241881422
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 5
  params:
    wn: 444.80813712114536
    zeta: 0.9518505820038221
  rmse_worst_axis: 0.2941914156799075
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 6
  params:
    wn: 255.74909304801707
    zeta: 1.1991213635799376
  rmse_worst_axis: 0.23554178329726333
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 7
  params:
    wn: 124.4864878521918
    zeta: 1.8735142850975237
  rmse_worst_axis: 0.4307516547363527
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 8
  params:
    wn: 25.13819804997154
    zeta: 0.4481198094926192
  rmse_worst_axis: 7.352751204899642
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 9
  params:
    wn: 21.344898912076214
    zeta: 1.7154537374314947
  rmse_worst_axis: 7.279343028939832
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 10
  params:
    wn: 235.6817132431718
    zeta: 0.5872312686585008
  rmse_worst_axis: 0.11964781491698859
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 11
  params:
    wn: 304.9882811857005
    zeta: 0.3667543649510525
  rmse_worst_axis: 0.10497323514921035
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 12
  params:
    wn: 277.9714218988414
    zeta: 0.34054441175890354
  rmse_worst_axis: 0.10438454362579215
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 13
  params:
    wn: 307.61667466452184
    zeta: 0.33671356498188465
  rmse_worst_axis: 1.4235351403403638
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 14
  params:
    wn: 53.97001729919105
    zeta: 0.832934532966215
  rmse_worst_axis: 1.3688809505193102
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 15
  params:
    wn: 125.8180413597405
    zeta: 0.39792325036991055
  rmse_worst_axis: 0.2904160702946188
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 16
  params:
    wn: 472.85629143123015
    zeta: 0.5275009606787051
  rmse_worst_axis: 2.402107358025428
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 17
  params:
    wn: 419.02300014030425
    zeta: 1.7701434957436528
  rmse_worst_axis: 0.28502157853600385
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 18
  params:
    wn: 185.80074713597372
    zeta: 0.6286624757817696
  rmse_worst_axis: 0.16044155515012287
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 19
  params:
    wn: 82.11809568013717
    zeta: 0.3115748752284242
  rmse_worst_axis: 0.6212244913219932
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 20
  params:
    wn: 175.3352153990655
    zeta: 0.3454102056137878
  rmse_worst_axis: 0.17457309807300295
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 21
  params:
    wn: 290.9737702367478
    zeta: 0.5625905075656847
  rmse_worst_axis: 0.09722542156607801
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 22
  params:
    wn: 317.38641685054046
    zeta: 0.474118954569677
  rmse_worst_axis: 0.09069814531042004
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 23
  params:
    wn: 348.86184550651694
    zeta: 0.7813763205352686
  rmse_worst_axis: 0.16438460830865514
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 24
  params:
    wn: 203.13737372864023
    zeta: 1.9368159131655216
  rmse_worst_axis: 0.46525458539554415
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 25
  params:
    wn: 489.14588642348326
    zeta: 0.321497067457448
  rmse_worst_axis: 6.87677914104774
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 26
  params:
    wn: 235.49613653987757
    zeta: 0.859425695204062
  rmse_worst_axis: 0.12962186014168614
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 27
  params:
    wn: 120.6565961887779
    zeta: 0.5731026918492763
  rmse_worst_axis: 0.31074728094563625
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 28
  params:
    wn: 300.9893708607202
    zeta: 0.744976200950086
  rmse_worst_axis: 0.13304173112369372
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 29
  params:
    wn: 56.82944666939601
    zeta: 0.6702744793858633
  rmse_worst_axis: 1.2490830343582369
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 30
  params:
    wn: 351.29114844396685
    zeta: 0.5728310930662971
  rmse_worst_axis: 0.14907583009659525
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 31
  params:
    wn: 231.96729660195507
    zeta: 0.47517175839373593
  rmse_worst_axis: 0.12201272984216108
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 32
  params:
    wn: 323.10720481898477
    zeta: 0.49249052943869515
  rmse_worst_axis: 0.08945615779407243
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 33
  params:
    wn: 139.9908885357364
    zeta: 0.7712161519296397
  rmse_worst_axis: 0.24313291471315165
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 34
  params:
    wn: 164.70199597141166
    zeta: 0.4950896507730181
  rmse_worst_axis: 0.1903422089629951
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 35
  params:
    wn: 39.307756022926334
    zeta: 1.7586919019670364
  rmse_worst_axis: 2.308482509642446
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 36
  params:
    wn: 341.225213622753
    zeta: 0.9564718089809977
  rmse_worst_axis: 0.19341841141065175
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 37
  params:
    wn: 402.8268194261358
    zeta: 0.4081761825998567
  rmse_worst_axis: 2.745838141635459
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 38
  params:
    wn: 317.0134937928284
    zeta: 0.505423885897683
  rmse_worst_axis: 0.09065525979225567
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 39
  params:
    wn: 156.46006500581817
    zeta: 1.0327455623875645
  rmse_worst_axis: 0.20432336921217192
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 40
  params:
    wn: 469.70848013225327
    zeta: 0.786933796475186
  rmse_worst_axis: 0.5159463591266056
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 41
  params:
    wn: 279.751638278258
    zeta: 0.4966307716341835
  rmse_worst_axis: 0.10066808139326126
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 42
  params:
    wn: 382.3768119524781
    zeta: 0.4896916995827843
  rmse_worst_axis: 0.882306153727451
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 43
  params:
    wn: 282.89359359867814
    zeta: 0.542609831245948
  rmse_worst_axis: 0.09962891513195465
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 44
  params:
    wn: 475.6665761979454
    zeta: 0.6781427981149376
  rmse_worst_axis: 0.8406425604227102
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 45
  params:
    wn: 371.6891099750771
    zeta: 0.704972568018625
  rmse_worst_axis: 0.20606521203452877
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 46
  params:
    wn: 388.7060595169955
    zeta: 1.2248102332215214
  rmse_worst_axis: 0.2391716931681937
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 47
  params:
    wn: 256.8354617614594
    zeta: 0.6412092871024397
  rmse_worst_axis: 0.10911127746596443
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 48
  params:
    wn: 227.76441383813528
    zeta: 0.3129835551752346
  rmse_worst_axis: 0.12624165844269827
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 49
  params:
    wn: 193.32383649558017
    zeta: 0.7686593187226739
  rmse_worst_axis: 0.15201201935127187
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 50
  params:
    wn: 308.57553920920975
    zeta: 0.6618076050723631
  rmse_worst_axis: 0.10440906295786098
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 51
  params:
    wn: 289.5156978747157
    zeta: 0.511678737539044
  rmse_worst_axis: 0.09772971163438435
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 52
  params:
    wn: 196.92073822942413
    zeta: 0.4622251531453209
  rmse_worst_axis: 0.14885438722280384
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 53
  params:
    wn: 403.096885345136
    zeta: 0.6286662330201827
  rmse_worst_axis: 0.440589582269976
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 54
  params:
    wn: 325.17647582141853
    zeta: 0.43479595716326835
  rmse_worst_axis: 0.09503780908362433
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 55
  params:
    wn: 338.05760200925056
    zeta: 0.44635868183625454
  rmse_worst_axis: 0.14458597982986068
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 56
  params:
    wn: 477.2022907445836
    zeta: 0.43749908432067286
  rmse_worst_axis: 4.17346532794703
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 57
  params:
    wn: 247.07795528349604
    zeta: 0.38142169910424223
  rmse_worst_axis: 0.11442331373501453
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 58
  params:
    wn: 145.2472732060864
    zeta: 0.5718863618298886
  rmse_worst_axis: 0.2299436156061223
  safety_events: 0
  env_steps: 3555
  feasible: true
- number: 59
  params:
    wn: 388.4255071966361
    zeta: 0.30822651642194676
  rmse_worst_axis: 5.429923215876044
  safety_events: 0
  env_steps: 3555
  feasible: true
