# ccnbd report (compare/, docs/report.md): a small report end to end from the prepared DEM and
# FEM outputs of tests/compare/data/report-fixture (seconds, no DEM or FEM run), checked by
# check_report.py (HTML parses, cells filled, results.json = tables); bad input writes nothing.
set(report_fx ${PROJECT_SOURCE_DIR}/tests/compare/data/report-fixture)
set(report_runs --fem-run C-8=${report_fx}/ystar-C-8 --dem-run C-8=${report_fx}/dem-C-8)

ccnbd_cli_test(report_fixture RC 0
               OUT "stage 7/7: cohesive on C-8: not computed.*wrote .*report.html"
               FILE ${work}/report_fixture/out/fig9_fronts_C-8.svg
               CMD report --specimens ${report_fx}/c8.csv --reference ${data}/reference-kic.csv
                   --methods isrm,wang2013,fem_stca,g_method,fem_curved,fem_isok,cohesive
                   ${report_runs} --fem-convergence ${report_fx}/convergence.csv
                   --out ${work}/report_fixture/out)
set_tests_properties(cli.report_fixture PROPERTIES FIXTURES_SETUP report_fixture)
find_program(CCNBD_PYTHON3 python3)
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
ccnbd_cli_test(report_dem_run_unknown_specimen RC 2
               OUT "--dem-run: specimen 'C-9' is not in .*c8.csv"
               NOFILE ${work}/report_dem_run_unknown_specimen/out
               CMD report --specimens ${report_fx}/c8.csv --reference ${data}/reference-kic.csv
                   --dem-run C-9=${report_fx}/dem-C-8 --out ${work}/report_dem_run_unknown_specimen/out)
ccnbd_cli_test(report_fem_run_missing RC 2
               OUT "--fem-run: .*dem-C-8/ystar.json does not exist"
               NOFILE ${work}/report_fem_run_missing/out
               CMD report --specimens ${report_fx}/c8.csv --reference ${data}/reference-kic.csv
                   --fem-run C-8=${report_fx}/dem-C-8 --out ${work}/report_fem_run_missing/out)
