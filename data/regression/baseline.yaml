# Regression baseline of `linefocus regress`: scene x speed x controller -> metrics
# (seed 1, no cube). Tolerances are in app/run_metric_table.cpp. Rewrite on purpose with
# `linefocus regress --update`.
runs:
  - scene: arm
    speed: normal
    controller: none
    metrics:
      in_dof_track: 0.05863779882724402
      in_dof_line: 0.011681889941362199
      rms_defocus_mm: 24.78430734002118
      max_defocus_mm: 42.84311294555664
      rms_defocus_line_mm: 52.46017068431194
      max_defocus_line_mm: 88
      longest_out_of_focus_mm: 132.0168066485239
      artifact_lines: 0
      max_jitter_px: 0.0010161985010803294
      rms_distortion_px: 86.54573876813096
      max_distortion_px: 181.44329897191784
      sharpness_ratio: 0
      adjustments: 0
      max_z_speed_mm_s: 0
      lines: 2217
  - scene: arm
    speed: normal
    controller: thesis
    metrics:
      in_dof_track: 1
      in_dof_line: 0.2900904939106873
      rms_defocus_mm: 0.3368604805389642
      max_defocus_mm: 1.707758075031279
      rms_defocus_line_mm: 32.232555144507295
      max_defocus_line_mm: 88
      longest_out_of_focus_mm: 0
      artifact_lines: 0
      max_jitter_px: 0.21041768443202574
      rms_distortion_px: 61.99801687681088
      max_distortion_px: 181.44329897191784
      sharpness_ratio: 0
      adjustments: 40
      max_z_speed_mm_s: 2.192978595279946
      lines: 2217
  - scene: arm
    speed: normal
    controller: thesis-compat
    metrics:
      in_dof_track: 1
      in_dof_line: 0.27584038114569165
      rms_defocus_mm: 0.4846718575496491
      max_defocus_mm: 2.269478682893663
      rms_defocus_line_mm: 32.412358450240745
      max_defocus_line_mm: 88
      longest_out_of_focus_mm: 0
      artifact_lines: 0
      max_jitter_px: 0.21618925563181893
      rms_distortion_px: 62.26588858787114
      max_distortion_px: 181.44329897263702
      sharpness_ratio: 0
      adjustments: 34
      max_z_speed_mm_s: 2.0274273047442697
      lines: 2217
  - scene: arm
    speed: high
    controller: none
    metrics:
      in_dof_track: 0.06126126126126126
      in_dof_line: 0.01240259009009009
      rms_defocus_mm: 24.72442488881924
      max_defocus_mm: 42.79303741455078
      rms_defocus_line_mm: 52.41891911745433
      max_defocus_line_mm: 88
      longest_out_of_focus_mm: 131.82703645020229
      artifact_lines: 0
      max_jitter_px: 0.005151578571552294
      rms_distortion_px: 86.50938999675553
      max_distortion_px: 181.44329904220456
      sharpness_ratio: 0
      adjustments: 0
      max_z_speed_mm_s: 0
      lines: 2220
  - scene: arm
    speed: high
    controller: thesis
    metrics:
      in_dof_track: 0.8612612612612612
      in_dof_line: 0.16964161036035985
      rms_defocus_mm: 1.7601110951982208
      max_defocus_mm: 3.911423011942233
      rms_defocus_line_mm: 33.414810585703975
      max_defocus_line_mm: 88
      longest_out_of_focus_mm: 9.551767036458997
      artifact_lines: 0
      max_jitter_px: 0.4363002362800735
      rms_distortion_px: 63.725435130912594
      max_distortion_px: 181.44329904220456
      sharpness_ratio: 0
      adjustments: 40
      max_z_speed_mm_s: 5.835106987064816
      lines: 2220
  - scene: arm
    speed: high
    controller: thesis-compat
    metrics:
      in_dof_track: 0.9531531531531532
      in_dof_line: 0.2071844031531535
      rms_defocus_mm: 1.4399287941983825
      max_defocus_mm: 4.656468997972041
      rms_defocus_line_mm: 33.177462306693414
      max_defocus_line_mm: 88
      longest_out_of_focus_mm: 6.5787004754419485
      artifact_lines: 0
      max_jitter_px: 0.3100456830658263
      rms_distortion_px: 63.39265923954472
      max_distortion_px: 181.44329904790138
      sharpness_ratio: 0
      adjustments: 30
      max_z_speed_mm_s: 5.835106987064816
      lines: 2220
  - scene: lego
    speed: normal
    controller: none
    metrics:
      in_dof_track: 0.40015785319652725
      in_dof_line: 0.7704538279400096
      rms_defocus_mm: 12.060285351186794
      max_defocus_mm: 18
      rms_defocus_line_mm: 7.714796812359532
      max_defocus_line_mm: 19.799999237060547
      longest_out_of_focus_mm: 48.07511885619461
      artifact_lines: 0
      max_jitter_px: 0.0010161985010803294
      rms_distortion_px: 4.837914729359611
      max_distortion_px: 19.595744680901376
      sharpness_ratio: 0
      adjustments: 0
      max_z_speed_mm_s: 0
      lines: 1267
  - scene: lego
    speed: normal
    controller: thesis
    metrics:
      in_dof_track: 0.8374112075769534
      in_dof_line: 0.49522888713496505
      rms_defocus_mm: 3.6939816381466164
      max_defocus_mm: 17.806045514894176
      rms_defocus_line_mm: 10.527111967612909
      max_defocus_line_mm: 18.007046764894298
      longest_out_of_focus_mm: 6.70521394573241
      artifact_lines: 114
      max_jitter_px: 1.1606124548929584
      rms_distortion_px: 18.369887081200183
      max_distortion_px: 45.30137901303002
      sharpness_ratio: 0
      adjustments: 6
      max_z_speed_mm_s: 5.835106987064816
      lines: 1267
  - scene: lego
    speed: normal
    controller: thesis-compat
    metrics:
      in_dof_track: 0.8089976322020521
      in_dof_line: 0.4753053472770322
      rms_defocus_mm: 4.13399982023435
      max_defocus_mm: 16.709435193374343
      rms_defocus_line_mm: 10.809516024912755
      max_defocus_line_mm: 18.25816784112748
      longest_out_of_focus_mm: 8.34988906449695
      artifact_lines: 65
      max_jitter_px: 0.7015067010211209
      rms_distortion_px: 18.77796990817552
      max_distortion_px: 45.897026283469025
      sharpness_ratio: 0
      adjustments: 6
      max_z_speed_mm_s: 5.835106987064816
      lines: 1267
  - scene: lego
    speed: high
    controller: none
    metrics:
      in_dof_track: 0.40625
      in_dof_line: 0.7727880859374936
      rms_defocus_mm: 11.99723161581934
      max_defocus_mm: 18
      rms_defocus_line_mm: 7.674502725721662
      max_defocus_line_mm: 19.799999237060547
      longest_out_of_focus_mm: 48.075118858998906
      artifact_lines: 0
      max_jitter_px: 0.005151578571552294
      rms_distortion_px: 4.812609048675779
      max_distortion_px: 19.59574476438213
      sharpness_ratio: 0
      adjustments: 0
      max_z_speed_mm_s: 0
      lines: 1280
  - scene: lego
    speed: high
    controller: thesis
    metrics:
      in_dof_track: 0.70390625
      in_dof_line: 0.4146391601562541
      rms_defocus_mm: 6.265575629471354
      max_defocus_mm: 17.893293881326024
      rms_defocus_line_mm: 11.100479679662683
      max_defocus_line_mm: 17.911595131326074
      longest_out_of_focus_mm: 13.657129160076138
      artifact_lines: 382
      max_jitter_px: 1.0739564249646758
      rms_distortion_px: 18.709919367024394
      max_distortion_px: 45.08436114590725
      sharpness_ratio: 0
      adjustments: 4
      max_z_speed_mm_s: 5.835106987064816
      lines: 1280
  - scene: lego
    speed: high
    controller: thesis-compat
    metrics:
      in_dof_track: 0.6953125
      in_dof_line: 0.4103422851562599
      rms_defocus_mm: 6.275850735075961
      max_defocus_mm: 17.95671476537471
      rms_defocus_line_mm: 11.043214969206316
      max_defocus_line_mm: 18.52017937219731
      longest_out_of_focus_mm: 13.663454833610217
      artifact_lines: 409
      max_jitter_px: 1.0887468558545303
      rms_distortion_px: 18.589925685060233
      max_distortion_px: 46.52645108904439
      sharpness_ratio: 0
      adjustments: 6
      max_z_speed_mm_s: 5.835106987064816
      lines: 1280
  - scene: stone
    speed: normal
    controller: none
    metrics:
      in_dof_track: 0.4357894736842105
      in_dof_line: 0.17108092105263153
      rms_defocus_mm: 9.933464266873285
      max_defocus_mm: 21.467573165893555
      rms_defocus_line_mm: 16.27637658332209
      max_defocus_line_mm: 21.467573165893555
      longest_out_of_focus_mm: 23.15196513337792
      artifact_lines: 0
      max_jitter_px: 0.0010161985010803294
      rms_distortion_px: 28.788054832020155
      max_distortion_px: 53.42392194238222
      sharpness_ratio: 0
      adjustments: 0
      max_z_speed_mm_s: 0
      lines: 950
  - scene: stone
    speed: normal
    controller: thesis
    metrics:
      in_dof_track: 0.8673684210526316
      in_dof_line: 0.29443552631578906
      rms_defocus_mm: 2.3590455025857686
      max_defocus_mm: 8.695629469474822
      rms_defocus_line_mm: 13.505656686334435
      max_defocus_line_mm: 25.654541376464543
      longest_out_of_focus_mm: 7.970348652474371
      artifact_lines: 0
      max_jitter_px: 0.34677450528985304
      rms_distortion_px: 25.865820420500462
      max_distortion_px: 63.0227326214626
      sharpness_ratio: 0
      adjustments: 17
      max_z_speed_mm_s: 5.098689177440602
      lines: 950
  - scene: stone
    speed: normal
    controller: thesis-compat
    metrics:
      in_dof_track: 0.8757894736842106
      in_dof_line: 0.32342631578947334
      rms_defocus_mm: 2.228908647429093
      max_defocus_mm: 8.325578877058529
      rms_defocus_line_mm: 12.992060782604282
      max_defocus_line_mm: 24.757131141550186
      longest_out_of_focus_mm: 7.464294769777588
      artifact_lines: 0
      max_jitter_px: 0.3667643922950653
      rms_distortion_px: 25.035473996026557
      max_distortion_px: 60.98623423271679
      sharpness_ratio: 0
      adjustments: 13
      max_z_speed_mm_s: 4.093964103844777
      lines: 950
  - scene: stone
    speed: high
    controller: none
    metrics:
      in_dof_track: 0.4375
      in_dof_line: 0.17101236979166673
      rms_defocus_mm: 9.988219240270048
      max_defocus_mm: 21.467573165893555
      rms_defocus_line_mm: 16.293245625091213
      max_defocus_line_mm: 21.467573165893555
      longest_out_of_focus_mm: 23.404992076091574
      artifact_lines: 0
      max_jitter_px: 0.005151578571552294
      rms_distortion_px: 28.793121757477078
      max_distortion_px: 53.423922181096465
      sharpness_ratio: 0
      adjustments: 0
      max_z_speed_mm_s: 0
      lines: 960
  - scene: stone
    speed: high
    controller: thesis
    metrics:
      in_dof_track: 0.6989583333333333
      in_dof_line: 0.17437695312499962
      rms_defocus_mm: 6.731272705383429
      max_defocus_mm: 16.0098007160982
      rms_defocus_line_mm: 15.044109787741448
      max_defocus_line_mm: 25.29845080843039
      longest_out_of_focus_mm: 18.281196513487743
      artifact_lines: 0
      max_jitter_px: 0.31946354388710896
      rms_distortion_px: 27.706773453607813
      max_distortion_px: 62.21611410309048
      sharpness_ratio: 0
      adjustments: 16
      max_z_speed_mm_s: 5.835106987064816
      lines: 960
  - scene: stone
    speed: high
    controller: thesis-compat
    metrics:
      in_dof_track: 0.7427083333333333
      in_dof_line: 0.197794921875
      rms_defocus_mm: 5.476581383399858
      max_defocus_mm: 14.009744437613906
      rms_defocus_line_mm: 14.235757979395304
      max_defocus_line_mm: 24.757131141550186
      longest_out_of_focus_mm: 15.62441362917464
      artifact_lines: 0
      max_jitter_px: 0.4605579013416754
      rms_distortion_px: 26.63561299758197
      max_distortion_px: 60.9862113803686
      sharpness_ratio: 0
      adjustments: 11
      max_z_speed_mm_s: 5.835106987064816
      lines: 960
