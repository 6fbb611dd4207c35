# ccnbd dem calibrate and ccnbd gmethod-study (issues 5 and 6): help texts and errors that write
# nothing (the runs themselves are tested in tests/dem/test_calibrate.cpp and documented in
# docs/dem-calibration.md and docs/gmethod-study.md).
ccnbd_cli_test(dem_calibrate_help RC 0 OUT "calibrate.*--strength-scene.*--modulus-scene.*--target-pmax"
               CMD dem calibrate --help)
ccnbd_cli_test(dem_calibrate_no_target RC 2 OUT "calibration: no target"
               NOFILE ${work}/dem_calibrate_no_target/out/calibration.csv
               CMD dem calibrate --strength-scene ${data}/scenes/brazilian-synthetic.toml
                   --out ${work}/dem_calibrate_no_target/out)
ccnbd_cli_test(dem_calibrate_target_without_scene RC 2 OUT "a modulus or Poisson's ratio target needs the modulus scene"
               NOFILE ${work}/dem_calibrate_target_without_scene/out/calibration.csv
               CMD dem calibrate --target-E 3.66 --out ${work}/dem_calibrate_target_without_scene/out)
ccnbd_cli_test(dem_calibrate_bad_tolerance RC nonzero OUT "--tolerance"
               CMD dem calibrate --target-E 3.66 --tolerance 2 --out ${work}/dem_calibrate_bad_tolerance)
ccnbd_cli_test(gmethod_study_help RC 0 OUT "gmethod-study.*--seeds.*--seeded-levels.*--tolerance"
               CMD gmethod-study --help)
ccnbd_cli_test(gmethod_study_not_ccnbd RC 2 OUT "ucs-synthetic.toml: key 'scene.shape': value 'ucs'"
               NOFILE ${work}/gmethod_study_not_ccnbd/out/study.json
               CMD gmethod-study ${data}/scenes/ucs-synthetic.toml --E 3.66 --nu 0.28
                   --out ${work}/gmethod_study_not_ccnbd/out)

# The multi-resolution packing against the uniform one at level 1 (issue 5): six seeds each of
# ccnbd-c8-level1-band14-ratio15-carved.toml (band 11 fine radii carved from the uniform packing
# of the same seed, outer radii 1.5 x: the design shown within 2 % at 160 pairs in
# docs/dem-calibration.md Sect. 3) and the uniform ccnbd-c8-level1.toml, to 75 % post-peak with
# the G-method (about 5 min on 2 threads), then scripts/check-multires.py --paired --decide
# not-outside on the runs table: it fails when the band packing's mean P_max or K_IC is shown
# (95 % interval wholly outside) to differ from the uniform one by more than 2 %. Six pairs
# cannot show the equivalence, but pairing narrows the interval to about a third of the unpaired
# one (seeds 8-13: P_max -2.67 ... +4.37 %, K_IC -5.67 ... +3.88 %; the free band's unpaired:
# -8.2 ... +6.7 %, -11.4 ... +1.6 %), so the test catches a band that is off by more than about
# 4.5 % (P_max) or 6 % (K_IC); the equivalence itself is the study's
# (CARVED=1 scripts/dem-multires.sh).
if(CCNBD_PYTHON3)
  add_test(NAME cli.dem_multires_level1
           COMMAND sh -c "rm -rf '${work}/dem_multires_level1' && '$<TARGET_FILE:ccnbd>' gmethod-study \
'${data}/scenes/ccnbd-c8-level1.toml' '${data}/scenes/ccnbd-c8-level1-band14-ratio15-carved.toml' \
--out '${work}/dem_multires_level1' --E 3.66 --nu 0.28 --seeds 6 --seeded-levels 2 --threads 2 --quiet \
&& '${CCNBD_PYTHON3}' '${PROJECT_SOURCE_DIR}/scripts/check-multires.py' \
'${work}/dem_multires_level1/study_runs.csv' ccnbd-c8-level1 ccnbd-c8-level1-band14-ratio15-carved \
--paired --decide not-outside")
  set_tests_properties(cli.dem_multires_level1 PROPERTIES TIMEOUT 900
                       PASS_REGULAR_EXPRESSION "P_max \\(paired by seed, 6 pairs.*check_multires: ok \\(not-outside\\)")

  # check-multires.py's verdicts on a prepared table (tests/cli/data/multires_levels.csv, 30 or 3
  # seeds a side): +0.2 % at 30 seeds is shown within 2 %; +10 % is shown outside; +1 % at 3 seeds
  # is unresolved (fails the equivalence, passes not-outside); a missing level exits 2 naming it.
  # On a runs table (tests/cli/data/multires_runs.csv: ten made-up runs a side, the uniform side
  # with one K_IC twice the others, as a failed G-method fit gives) the plain means leave K_IC
  # unresolved (-8.89 %, interval -29.5 ... +11.7 %); 20 % trimmed means (Yuen) cut the outlier:
  # +0.12 %, -0.61 ... +0.86 % (by hand: trimmed means 800 and 801 kPa m^0.5, winsorized
  # variances 11.6 (kPa m^0.5)^2, df 10, t 2.228); --trim on a levels table is an error.
  set(multires_table ${CMAKE_CURRENT_SOURCE_DIR}/data/multires_levels.csv)
  set(multires_runs ${CMAKE_CURRENT_SOURCE_DIR}/data/multires_runs.csv)
  function(check_multires_test name regex table)
    add_test(NAME cli.check_multires_${name}
             COMMAND ${CCNBD_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/check-multires.py ${table} ${ARGN})
    set_tests_properties(cli.check_multires_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
  endfunction()
  check_multires_test(within
                      "P_max: .*difference \\+0\\.20 % .*: within.*K_IC: .*within.*check_multires: ok \\(equivalence\\)"
                      ${multires_table} uniform same)
  check_multires_test(outside
                      "check_multires: FAILED \\(not-outside\\): P_max outside \\(\\+8\\.96 .* \\+11\\.04 %\\)"
                      ${multires_table} uniform off --decide not-outside)
  check_multires_test(unresolved "check_multires: FAILED \\(equivalence\\): P_max unresolved" ${multires_table}
                      uniform few)
  check_multires_test(unresolved_not_outside "unresolved.*check_multires: ok \\(not-outside\\)"
                      ${multires_table} uniform few --decide not-outside)
  check_multires_test(no_level "multires_levels.csv: no level 'band' \\(levels: uniform, same, off, few\\)"
                      ${multires_table} uniform band)
  check_multires_test(runs_means
                      "K_IC \\(means\\): .*difference -8\\.89 % .*check_multires: FAILED \\(equivalence\\): K_IC unresolved"
                      ${multires_runs} uniform band)
  check_multires_test(runs_trimmed
                      "K_IC \\(20 % trimmed means \\(Yuen\\)\\): .*\\(n 10, 6 kept\\).*difference \\+0\\.12 % .*interval -0\\.61 .* \\+0\\.86 %, df 10\\.0\\).*check_multires: ok \\(equivalence\\)"
                      ${multires_runs} uniform band --trim 0.2)
  check_multires_test(trim_needs_runs "--trim needs a runs table .*multires_levels.csv is a levels table"
                      ${multires_table} uniform same --trim 0.2)
  # --seeds 8-16 drops seed 17 (the uniform K_IC outlier): plain means +0.13 %, interval
  # -0.45 ... +0.70 % (by hand: means 799.1 and 800.1 kPa m^0.5, variances 20.0 (kPa m^0.5)^2 a
  # side, se 0.27 %, df 16, t 2.120); --critical 2.453 on the 30-seed "same" row: +0.20 % +-
  # 2.453 x 0.52 % = -1.07 ... +1.47 %; malformed or reversed seed ranges and --seeds on a levels
  # table exit 2 with the reason.
  check_multires_test(runs_seeds
                      "K_IC \\(means\\): .*\\(n 9, 9 kept\\).*difference \\+0\\.13 % .*interval -0\\.45 .* \\+0\\.70 %, df 16\\.0\\).*check_multires: ok \\(equivalence\\)"
                      ${multires_runs} uniform band --seeds 8-16)
  check_multires_test(critical
                      "P_max: .*difference \\+0\\.20 % .*interval \\+-2\\.453 se -1\\.07 .* \\+1\\.47 %.*check_multires: ok"
                      ${multires_table} uniform same --critical 2.453)
  check_multires_test(seeds_malformed "--seeds '9-x' is not LO-HI" ${multires_runs} uniform band --seeds 9-x)
  check_multires_test(seeds_reversed "--seeds 17-8: LO is above HI" ${multires_runs} uniform band --seeds 17-8)
  check_multires_test(seeds_needs_runs "--seeds needs a runs table .*multires_levels.csv is a levels table"
                      ${multires_table} uniform same --seeds 8-16)
  check_multires_test(seeds_empty "no level 'uniform' with seeds 30-40 \\(levels: \\)"
                      ${multires_runs} uniform band --seeds 30-40)
  # --paired (runs paired by seed): the level "short" has seeds 8-11 only, its P_max 1.01 x the
  # uniform's +-10 N (+10, -10, +10, -10): d = +1.00 %, e_s = b_s - 1.01 u_s = +-10 N, sd(e)
  # 11.55 N, se 11.55 / (2 x 4950) = 0.12 %, t(3) 3.182: +0.63 ... +1.37 %, correlation +0.897
  # (by hand); 6 uniform runs unpaired. A seed twice on one side, --paired with --trim or on a
  # levels table exit 2 with the reason.
  check_multires_test(paired
                      "P_max \\(paired by seed, 4 pairs, 6 unpaired runs left out\\): uniform 4950 N, band 5000 N, correlation \\+0\\.897, difference \\+1\\.00 % \\(standard error 0\\.12 %, 95 % interval \\+0\\.63 … \\+1\\.37 %, df 3\\.0\\): within.*check_multires: ok \\(equivalence\\)"
                      ${multires_runs} uniform short --paired)
  check_multires_test(paired_duplicate_seed "level 'dup' has seed 8 twice" ${multires_runs} uniform dup --paired)
  check_multires_test(paired_trim "--paired works on plain means" ${multires_runs} uniform band --paired --trim 0.2)
  check_multires_test(paired_needs_runs "--paired needs a runs table .*multires_levels.csv is a levels table"
                      ${multires_table} uniform same --paired)
endif()
