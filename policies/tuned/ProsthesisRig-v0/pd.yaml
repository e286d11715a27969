env_id: gaitgym/ProsthesisRig-v0
baseline: pd
params:
  wn.0: 119.34595235098577
  wn.1: 88.373036197328
  zeta: 1.2382873786545805
defaults:
  wn.0: 30.0
  wn.1: 30.0
  zeta: 1.0
objective:
  metric: rmse_thigh
  unit: deg
  best: 0.21723589056300852
  defaults: 0.8435483085014287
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
    low: 5.0
    high: 150.0
    log: true
  wn.1:
    low: 5.0
    high: 150.0
    log: true
  zeta:
    low: 0.5
    high: 2.0
    log: false
budget:
  trials: 60
  episodes: 300
  env_steps: 182400
  wall_clock_s: 53.8
  sampler: optuna TPESampler(seed=0), constrained, the defaults as trial 0
command: gaitgym tune --env gaitgym/ProsthesisRig-v0 --policy pd --trials 60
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
    wn.0: 30.0
    wn.1: 30.0
    zeta: 1.0
  rmse_thigh: 0.8435483085014287
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 1
  params:
    wn.0: 32.3321135870728
    wn.1: 56.9365854608453
    zeta: 1.4041450641074658
  rmse_thigh: 0.3203270066941964
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 2
  params:
    wn.0: 31.902780460222267
    wn.1: 21.12319037124229
    zeta: 1.4688411695999841
  rmse_thigh: 1.0301816047679333
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 3
  params:
    wn.0: 22.148247852321475
    wn.1: 103.80705210007643
    zeta: 1.9454941407515438
  rmse_thigh: 0.15189193903786988
  safety_events: 10
  env_steps: 3040
  feasible: false
- number: 4
  params:
    wn.0: 18.422969017505483
    wn.1: 73.86588167146779
    zeta: 1.2933423796293568
  rmse_thigh: 0.11844850047534325
  safety_events: 4
  env_steps: 3040
  feasible: false
- number: 5
  params:
    wn.0: 34.51760853996755
    wn.1: 116.46313382487206
    zeta: 0.6065540872968305
  rmse_thigh: 0.1674169423649407
  safety_events: 2
  env_steps: 3040
  feasible: false
- number: 6
  params:
    wn.0: 6.724663307565399
    wn.1: 5.355931684873213
    zeta: 1.748929768321907
  rmse_thigh: 7.149240175865616
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 7
  params:
    wn.0: 70.53454686775734
    wn.1: 96.40142205016724
    zeta: 1.967927513349146
  rmse_thigh: 0.27681317392113874
  safety_events: 7
  env_steps: 3040
  feasible: false
- number: 8
  params:
    wn.0: 75.7572332728269
    wn.1: 24.023206748757378
    zeta: 1.6707937644296833
  rmse_thigh: 1.1018628085923419
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 9
  params:
    wn.0: 7.476109826414981
    wn.1: 44.076890256845964
    zeta: 0.7150299311135696
  rmse_thigh: 0.3516349076255786
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 10
  params:
    wn.0: 67.7556582549273
    wn.1: 8.88267507516596
    zeta: 0.6881901608906759
  rmse_thigh: 5.10398244454114
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 11
  params:
    wn.0: 40.7106868819466
    wn.1: 26.953600660200276
    zeta: 1.1574333693638372
  rmse_thigh: 0.9524706540373833
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 12
  params:
    wn.0: 14.421907230570538
    wn.1: 12.682064010829972
    zeta: 0.9053210039158914
  rmse_thigh: 2.8884779755995735
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 13
  params:
    wn.0: 54.488796635039385
    wn.1: 104.72465558455062
    zeta: 1.1210533401085492
  rmse_thigh: 0.13828155899742856
  safety_events: 8
  env_steps: 3040
  feasible: false
- number: 14
  params:
    wn.0: 137.0104301059607
    wn.1: 36.94783579486689
    zeta: 1.1064574051098237
  rmse_thigh: 0.5778600935985522
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 15
  params:
    wn.0: 108.19667571106127
    wn.1: 41.55169346696833
    zeta: 1.3991010834408286
  rmse_thigh: 0.4599505199529895
  safety_events: 2
  env_steps: 3040
  feasible: false
- number: 16
  params:
    wn.0: 149.5999729313579
    wn.1: 19.735503070217124
    zeta: 1.02559466490715
  rmse_thigh: 2.3919655554298624
  safety_events: 9
  env_steps: 3040
  feasible: false
- number: 17
  params:
    wn.0: 8.332609985570507
    wn.1: 38.20699383397562
    zeta: 1.3998129819631615
  rmse_thigh: 0.4017220820522974
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 18
  params:
    wn.0: 137.2757794720122
    wn.1: 61.44694661315715
    zeta: 0.6703634566498233
  rmse_thigh: 0.29147445763214297
  safety_events: 3
  env_steps: 3040
  feasible: false
- number: 19
  params:
    wn.0: 28.662322934522727
    wn.1: 56.36969971276948
    zeta: 1.680908450056307
  rmse_thigh: 0.3240240725040489
  safety_events: 4
  env_steps: 3040
  feasible: false
- number: 20
  params:
    wn.0: 8.24970392288607
    wn.1: 80.4572456252756
    zeta: 1.5889648850369957
  rmse_thigh: 0.10889222299872603
  safety_events: 10
  env_steps: 3040
  feasible: false
- number: 21
  params:
    wn.0: 64.35596030551059
    wn.1: 78.19915581218535
    zeta: 1.5159110830979643
  rmse_thigh: 0.22515146816718484
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 22
  params:
    wn.0: 46.78734891864317
    wn.1: 65.41150705394831
    zeta: 0.7597936870316349
  rmse_thigh: 0.25907262929651126
  safety_events: 1
  env_steps: 3040
  feasible: false
- number: 23
  params:
    wn.0: 118.45189739144136
    wn.1: 73.52403171051938
    zeta: 1.2165381573921967
  rmse_thigh: 0.23160615266290369
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 24
  params:
    wn.0: 102.41785294322725
    wn.1: 48.582081121146004
    zeta: 0.9803950873466987
  rmse_thigh: 0.40065703330571945
  safety_events: 1
  env_steps: 3040
  feasible: false
- number: 25
  params:
    wn.0: 88.85878952141339
    wn.1: 22.077320244493652
    zeta: 1.3051503069060306
  rmse_thigh: 1.402544483548444
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 26
  params:
    wn.0: 89.74389792963618
    wn.1: 93.54847970766238
    zeta: 0.8628828329735898
  rmse_thigh: 0.15559423528297514
  safety_events: 5
  env_steps: 3040
  feasible: false
- number: 27
  params:
    wn.0: 123.41935575337706
    wn.1: 70.18068591416989
    zeta: 1.2500889502364538
  rmse_thigh: 0.25599994417738237
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 28
  params:
    wn.0: 26.528927324851264
    wn.1: 142.6658731641085
    zeta: 1.2198870205529349
  rmse_thigh: 0.11783743970703972
  safety_events: 9
  env_steps: 3040
  feasible: false
- number: 29
  params:
    wn.0: 142.90292939568317
    wn.1: 134.67910547224938
    zeta: 1.308838037131152
  rmse_thigh: 0.16793278945688178
  safety_events: 9
  env_steps: 3040
  feasible: false
- number: 30
  params:
    wn.0: 96.42717558268802
    wn.1: 131.30996370568474
    zeta: 1.2969436484298928
  rmse_thigh: 0.1415016275172142
  safety_events: 7
  env_steps: 3040
  feasible: false
- number: 31
  params:
    wn.0: 47.118137856548884
    wn.1: 59.20267169139029
    zeta: 1.1508208159900717
  rmse_thigh: 0.3091075716890173
  safety_events: 2
  env_steps: 3040
  feasible: false
- number: 32
  params:
    wn.0: 95.37324795540799
    wn.1: 32.88361006510708
    zeta: 1.1621334227679032
  rmse_thigh: 0.6924179221967589
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 33
  params:
    wn.0: 93.74539547928559
    wn.1: 75.75787622527562
    zeta: 1.246926265361879
  rmse_thigh: 0.22849767534330753
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 34
  params:
    wn.0: 45.624192762916735
    wn.1: 51.721891844031205
    zeta: 1.3762186868168982
  rmse_thigh: 0.3650512056607782
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 35
  params:
    wn.0: 113.81351356056632
    wn.1: 61.261260163515914
    zeta: 1.3405119382381283
  rmse_thigh: 0.28045811917214775
  safety_events: 4
  env_steps: 3040
  feasible: false
- number: 36
  params:
    wn.0: 119.34595235098577
    wn.1: 88.373036197328
    zeta: 1.2382873786545805
  rmse_thigh: 0.21723589056300852
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 37
  params:
    wn.0: 149.36922644580358
    wn.1: 81.8483103186229
    zeta: 1.2435874423859978
  rmse_thigh: 0.2214987899459086
  safety_events: 1
  env_steps: 3040
  feasible: false
- number: 38
  params:
    wn.0: 79.97879093403176
    wn.1: 84.02112621727682
    zeta: 1.253461169472959
  rmse_thigh: 0.22183539500588245
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 39
  params:
    wn.0: 122.94127216545947
    wn.1: 97.60389404163915
    zeta: 1.065586750649138
  rmse_thigh: 0.16236434872189484
  safety_events: 3
  env_steps: 3040
  feasible: false
- number: 40
  params:
    wn.0: 136.0428738017981
    wn.1: 136.06851660172148
    zeta: 1.504732769773921
  rmse_thigh: 0.18781658614519653
  safety_events: 10
  env_steps: 3040
  feasible: false
- number: 41
  params:
    wn.0: 89.65338177372517
    wn.1: 72.52096637511886
    zeta: 1.200530429311558
  rmse_thigh: 0.23580717076179294
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 42
  params:
    wn.0: 65.44593874417076
    wn.1: 105.64683521200853
    zeta: 1.3325074054162807
  rmse_thigh: 0.19777322749498516
  safety_events: 6
  env_steps: 3040
  feasible: false
- number: 43
  params:
    wn.0: 93.92318207162079
    wn.1: 55.03795732336989
    zeta: 1.5749752018728622
  rmse_thigh: 0.31772331188690184
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 44
  params:
    wn.0: 79.31731493140664
    wn.1: 73.04448228324154
    zeta: 1.232902635916916
  rmse_thigh: 0.23423531110277057
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 45
  params:
    wn.0: 115.1541881519057
    wn.1: 93.55838474133857
    zeta: 1.4664245218354628
  rmse_thigh: 0.22082076303538542
  safety_events: 8
  env_steps: 3040
  feasible: false
- number: 46
  params:
    wn.0: 58.55965115647973
    wn.1: 41.780542753208785
    zeta: 1.0105365304937206
  rmse_thigh: 0.4910592300407897
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 47
  params:
    wn.0: 48.066659866740856
    wn.1: 70.84362817466274
    zeta: 1.3390375917006894
  rmse_thigh: 0.25433112092732585
  safety_events: 3
  env_steps: 3040
  feasible: false
- number: 48
  params:
    wn.0: 63.036721258641
    wn.1: 64.42510796721845
    zeta: 1.1560655644707751
  rmse_thigh: 0.28043296564479914
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 49
  params:
    wn.0: 79.36615605466346
    wn.1: 49.43509081993778
    zeta: 1.1069940694453684
  rmse_thigh: 0.38200438838746476
  safety_events: 3
  env_steps: 3040
  feasible: false
- number: 50
  params:
    wn.0: 64.98337408874919
    wn.1: 78.57231791718601
    zeta: 0.9753843995331121
  rmse_thigh: 0.22463947429878242
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 51
  params:
    wn.0: 81.64337516394971
    wn.1: 49.22717270394033
    zeta: 1.304708240182589
  rmse_thigh: 0.3742037417922056
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 52
  params:
    wn.0: 81.49811551162443
    wn.1: 145.83428787325224
    zeta: 0.9927422335536573
  rmse_thigh: 0.12703282285702663
  safety_events: 10
  env_steps: 3040
  feasible: false
- number: 53
  params:
    wn.0: 56.626587613307045
    wn.1: 81.7927191353584
    zeta: 1.2409112556429238
  rmse_thigh: 0.22908818280594395
  safety_events: 1
  env_steps: 3040
  feasible: false
- number: 54
  params:
    wn.0: 112.8148221673247
    wn.1: 69.90227519164665
    zeta: 1.0291162775608709
  rmse_thigh: 0.2511188733427492
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 55
  params:
    wn.0: 74.0366186889583
    wn.1: 124.7214871439811
    zeta: 1.2189036003454206
  rmse_thigh: 0.14869303237433473
  safety_events: 8
  env_steps: 3040
  feasible: false
- number: 56
  params:
    wn.0: 144.02365329761233
    wn.1: 50.31783808800048
    zeta: 1.40591313002224
  rmse_thigh: 0.3522403533507605
  safety_events: 0
  env_steps: 3040
  feasible: true
- number: 57
  params:
    wn.0: 65.44979946387274
    wn.1: 95.9917390178234
    zeta: 0.9540777859643176
  rmse_thigh: 0.16616535824470133
  safety_events: 2
  env_steps: 3040
  feasible: false
- number: 58
  params:
    wn.0: 84.50282124436053
    wn.1: 100.59783560093418
    zeta: 1.4105513888054535
  rmse_thigh: 0.21880927332725797
  safety_events: 6
  env_steps: 3040
  feasible: false
- number: 59
  params:
    wn.0: 68.78144102948505
    wn.1: 58.94841343625657
    zeta: 0.900050286752622
  rmse_thigh: 0.3001188407447743
  safety_events: 4
  env_steps: 3040
  feasible: false
