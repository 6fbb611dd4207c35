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
