# ccnbd report (compare/, docs/report.md): a small report end to end from the prepared DEM and
# FEM Y* outputs of tests/compare/data/report-fixture, with the other FEM stages at a coarse
# level (about 15 s), checked by check_report.py (HTML parses, cells filled, results.json =
# tables); bad input writes nothing.
set(report_fx ${PROJECT_SOURCE_DIR}/tests/compare/data/report-fixture)
# The fixture's runs are given; its cohesive stage keeps the assumed sigma_t (--dem-material none:
# no Brazilian DEM run; the fixture has no scenes/ or materials/ folder next to its specimen file).
set(report_runs --fem-run C-8=${report_fx}/ystar-C-8 --dem-run C-8=${report_fx}/dem-C-8
                --dem-material none)

# The FEM stages on the fixture run for real, at a coarse level: fem_curved at h_front 1.2 mm;
# iso-K at one area, 2 solves, h_front 1.2 mm; the cohesive inverse problem on a 3 mm P1 mesh
# with 2 forward runs (flagged not converged). Every cell is filled or says why not.
set(report_coarse --curved-set mesh.h_front=1.2e-3
                  --isok-areas 1 --isok-set mesh.h_front=1.2e-3 --isok-set isok.max_iterations=2
                  --cohesive-set mesh.h_front=3e-3 --cohesive-set mesh.h_global=10e-3
                  --cohesive-set mesh.refine_layers=3 --cohesive-set inverse.max_evaluations=2)
ccnbd_cli_test(report_fixture RC 0
               OUT "stage 6/7: fem_isok on C-8: K_IC [0-9.]+ MPa.*stage 7/7: cohesive on C-8: (K_IC|not computed).*wrote .*report.html"
               FILE ${work}/report_fixture/out/fig9_fronts_C-8.svg
               CMD report --specimens ${report_fx}/c8.csv --reference ${data}/reference-kic.csv
                   --methods isrm,wang2013,fem_stca,g_method,fem_curved,fem_isok,cohesive
                   ${report_runs} ${report_coarse} --fem-convergence ${report_fx}/convergence.csv
                   --dem-resolution ${report_fx}/study_runs.csv
                   --out ${work}/report_fixture/out)
set_tests_properties(cli.report_fixture PROPERTIES FIXTURES_SETUP report_fixture)
if(CCNBD_PYTHON3)
  add_test(NAME cli.report_fixture_check
           COMMAND ${CCNBD_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py
                   ${work}/report_fixture/out)
  set_tests_properties(cli.report_fixture_check PROPERTIES FIXTURES_REQUIRED report_fixture
                       PASS_REGULAR_EXPRESSION "check_report: ok")
endif()

ccnbd_cli_test(report_fixture_bad_row RC 2
               OUT "c8-bad-row.csv:12: field 'Pmax_N': value -5 is out of range"
               NOFILE ${work}/report_fixture_bad_row/out
               CMD report --specimens ${report_fx}/c8-bad-row.csv --reference ${data}/reference-kic.csv
                   ${report_runs} --out ${work}/report_fixture_bad_row/out)
# A --dem-resolution file that is not a `ccnbd gmethod study` table: exit 2 before any stage.
ccnbd_cli_test(report_bad_dem_resolution RC 2
               OUT "--dem-resolution: .*c8.csv: not a .ccnbd gmethod study. table"
               NOFILE ${work}/report_bad_dem_resolution/out
               CMD report --specimens ${report_fx}/c8.csv --reference ${data}/reference-kic.csv
                   ${report_runs} --dem-resolution ${report_fx}/c8.csv
                   --out ${work}/report_bad_dem_resolution/out)
ccnbd_cli_test(report_dem_run_unknown_specimen RC 2
               OUT "--dem-run: value 'C-9' is not in .*c8.csv"
               NOFILE ${work}/report_dem_run_unknown_specimen/out
               CMD report --specimens ${report_fx}/c8.csv --reference ${data}/reference-kic.csv
                   --dem-run C-9=${report_fx}/dem-C-8 --out ${work}/report_dem_run_unknown_specimen/out)
# A calibrated material made for another scene (the jaws' material on the rigid-wall scene): exit
# 2 before any stage, naming the material file, both scenes and the key that differs.
ccnbd_cli_test(report_material_other_scene RC 2
               OUT "dazhou-sandstone-calibrated-c8-coarse-jaws.toml: the material was calibrated on the scene .*ccnbd-c8-coarse-jaws.toml, not on .*ccnbd-c8-coarse.toml .*platen.jaw_radius_ratio = 0 in the scene, 1.5 in the material's"
               NOFILE ${work}/report_material_other_scene/out
               CMD report --specimens ${data}/dazhou-ccnbd.csv --methods isrm,g_method
                   --dem-scene ${data}/scenes/ccnbd-c8-coarse.toml
                   --dem-material ${data}/materials/dazhou-sandstone-calibrated-c8-coarse-jaws.toml
                   --out ${work}/report_material_other_scene/out)
ccnbd_cli_test(report_material_not_calibrated RC 2
               OUT "dazhou-sandstone-table2.toml.*not a calibrated key"
               NOFILE ${work}/report_material_not_calibrated/out
               CMD report --specimens ${data}/dazhou-ccnbd.csv --methods isrm,g_method
                   --dem-scene ${data}/scenes/ccnbd-c8-coarse-jaws.toml
                   --dem-material ${data}/materials/dazhou-sandstone-table2.toml
                   --out ${work}/report_material_not_calibrated/out)
ccnbd_cli_test(report_fem_run_missing RC 2
               OUT "--fem-run: .*dem-C-8/ystar.json does not exist"
               NOFILE ${work}/report_fem_run_missing/out
               CMD report --specimens ${report_fx}/c8.csv --reference ${data}/reference-kic.csv
                   --fem-run C-8=${report_fx}/dem-C-8 --out ${work}/report_fem_run_missing/out)

# --jobs: the stages of the four Dazhou specimens in 2 worker processes give the same cells as
# one process (file methods only: seconds); a bad --isok-set key is an error before anything.
ccnbd_cli_test(report_jobs_2 RC 0 OUT "worker C-35 done.*wrote"
               CMD report --specimens ${data}/dazhou-ccnbd.csv --methods isrm,wang2013 --jobs 2
                   --no-png --out ${work}/report_jobs/two)
ccnbd_cli_test(report_jobs_1 RC 0 OUT "wrote"
               CMD report --specimens ${data}/dazhou-ccnbd.csv --methods isrm,wang2013 --jobs 1
                   --no-png --out ${work}/report_jobs/one)
set_tests_properties(cli.report_jobs_2 cli.report_jobs_1 PROPERTIES FIXTURES_SETUP report_jobs)
if(CCNBD_PYTHON3)
  add_test(NAME cli.report_jobs_same
           COMMAND ${CCNBD_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py --same
                   ${work}/report_jobs/one ${work}/report_jobs/two)
  set_tests_properties(cli.report_jobs_same PROPERTIES FIXTURES_REQUIRED report_jobs
                       PASS_REGULAR_EXPRESSION "check_report: same, 8 cells")
endif()
ccnbd_cli_test(report_bad_isok_set RC 2 OUT "--isok-set.*isok.nodes"
               NOFILE ${work}/report_bad_isok_set/out
               CMD report --specimens ${report_fx}/c8.csv --reference ${data}/reference-kic.csv
                   --isok-set isok.nodes=1 --dem-material none --out ${work}/report_bad_isok_set/out)

# The G-method stage over packing seeds: two seeds of the coarsest C-8 scene (1.9 mm particles,
# about 10 s a run) with the scene's own micro-parameters; each cell is the seeds' mean with its
# 95 % interval, results.json keeps every seed, Fig. 7's data hold the G used (check_report.py
# --seeds), with the FEM stages so that the consistency check runs over both seeds with its parts
# and the second route on the DEM front.
ccnbd_cli_test(report_gmethod_seeds RC 0 OUT "g_method on C-8: K_IC [0-9.]+ MPa.*fem_curved on C-8.*wrote"
               CMD report --specimens ${report_fx}/c8.csv --reference ${data}/reference-kic.csv
                   --methods fem_stca,g_method,fem_curved --dem-scene ${data}/scenes/ccnbd-c8-level0.toml
                   --dem-material none --dem-seeds 2 --jobs 1 --threads 2 --no-png
                   --out ${work}/report_gmethod_seeds/out)
set_tests_properties(cli.report_gmethod_seeds PROPERTIES FIXTURES_SETUP report_gmethod_seeds)
if(CCNBD_PYTHON3)
  add_test(NAME cli.report_gmethod_seeds_check
           COMMAND ${CCNBD_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py --seeds 2
                   ${work}/report_gmethod_seeds/out)
  set_tests_properties(cli.report_gmethod_seeds_check PROPERTIES FIXTURES_REQUIRED
                       report_gmethod_seeds PASS_REGULAR_EXPRESSION "check_report: seeds ok")
endif()

# The cohesive model's sigma_t from the DEM material (issue 26): a material calibrated in one
# iteration on the coarsest C-8 scene (targets its own Table 2 responses to 5 %: P_max 5039.5 N,
# E 1.401 GPa and nu 0.166 of the synthetic UCS cylinder), then the report's cohesive stage: one
# Brazilian DEM run of that scene without its notch gives sigma_t, named in the method's source,
# and the cell carries no "assumed sigma_t" flag (check_report.py --sigma-t-from-dem).
ccnbd_cli_test(report_sigma_t_material RC 0 OUT "converged in 1 iterations"
               FILE ${work}/report_sigma_t_material/material.toml
               CMD dem calibrate --strength-scene ${data}/scenes/ccnbd-c8-level0.toml
                   --target-pmax 5100 --modulus-scene ${data}/scenes/ucs-synthetic.toml
                   --target-E 1.40 --target-nu 0.166 --tolerance 0.05 --max-iterations 2
                   --threads 2 --out ${work}/report_sigma_t_material/cal
                   --material-out ${work}/report_sigma_t_material/material.toml)
ccnbd_cli_test(report_sigma_t_from_dem RC 0
               OUT "DEM Brazilian test of the material.*stage 1/1: cohesive on C-8.*wrote"
               CMD report --specimens ${report_fx}/c8.csv --reference ${data}/reference-kic.csv
                   --methods cohesive --dem-scene ${data}/scenes/ccnbd-c8-level0.toml
                   --dem-material ${work}/report_sigma_t_material/material.toml
                   --cohesive-set mesh.h_front=3e-3 --cohesive-set mesh.h_global=10e-3
                   --cohesive-set mesh.refine_layers=3 --cohesive-set inverse.max_evaluations=2
                   --jobs 1 --threads 2 --no-png --out ${work}/report_sigma_t_from_dem/out)
set_tests_properties(cli.report_sigma_t_material PROPERTIES FIXTURES_SETUP report_sigma_t_material)
set_tests_properties(cli.report_sigma_t_from_dem PROPERTIES FIXTURES_REQUIRED report_sigma_t_material
                     FIXTURES_SETUP report_sigma_t_from_dem)
if(CCNBD_PYTHON3)
  add_test(NAME cli.report_sigma_t_from_dem_check
           COMMAND ${CCNBD_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py --sigma-t-from-dem
                   ${work}/report_sigma_t_from_dem/out)
  set_tests_properties(cli.report_sigma_t_from_dem_check PROPERTIES FIXTURES_REQUIRED
                       report_sigma_t_from_dem PASS_REGULAR_EXPRESSION "check_report: sigma_t ok")
endif()
