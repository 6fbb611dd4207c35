# The ensembles: ccnbd ystar-table over MPI ranks, stop/kill and resume (ystar_table_ensemble.sh),
# and bad grids refused before any work.
find_program(CCNBD_MPIRUN NAMES mpirun mpiexec)
if(CCNBD_MPIRUN)
  add_test(NAME cli.ystar_table_np1_np2_resume
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ystar_table_ensemble.sh $<TARGET_FILE:ccnbd>
                   ${CCNBD_MPIRUN} ${work}/ystar_table_ensemble ${data}/isrm-ccnbd-validity.csv)
  set_tests_properties(cli.ystar_table_np1_np2_resume PROPERTIES TIMEOUT 600)
endif()
ccnbd_cli_test(ystar_table_help RC 0 OUT "validity range.*mpirun.*--max-members.*--held-out"
               CMD ystar-table --help)
ccnbd_cli_test(ystar_table_bad_alpha0 RC 2
               OUT "table.alpha0_max = 0.35 must be <= table.alpha1_min - 0.1 = 0.3"
               NOFILE ${work}/ystar_table_bad_alpha0/out/ystar_table
               CMD ystar-table -o out --validity ${data}/isrm-ccnbd-validity.csv
                   --set table.alpha0_max=0.35)
ccnbd_cli_test(ystar_table_bad_count RC 2 OUT "table.n_alpha0.*0.*\\[1, 50\\]"
               NOFILE ${work}/ystar_table_bad_count/out/parameters
               CMD ystar-table -o out --set table.n_alpha0=0)
ccnbd_cli_test(ystar_table_mpi_mode_fixed RC 2 OUT "ystar.mpi_mode: fixed to 'serial'"
               CMD ystar-table -o out --set ystar.mpi_mode=alphas)
ccnbd_cli_test(ystar_table_no_ligament RC 2
               OUT "alphaB = 1.05 admits no valid alpha1 >= 0.4 under .*isrm-ccnbd-validity.csv: outside the validity range"
               NOFILE ${work}/ystar_table_no_ligament/out/parameters
               CMD ystar-table -o out --validity ${data}/isrm-ccnbd-validity.csv
                   --references none --set table.alphaB_max=1.3)

# The DEM ensemble: ccnbd gmethod-study under mpirun (each run on one rank), np 1 = np 2.
if(CCNBD_MPIRUN)
  add_test(NAME cli.gmethod_study_np1_np2
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gmethod_study_ensemble.sh $<TARGET_FILE:ccnbd>
                   ${CCNBD_MPIRUN} ${work}/gmethod_study_ensemble
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/ccnbd-tiny.toml)
  set_tests_properties(cli.gmethod_study_np1_np2 PROPERTIES TIMEOUT 600)
endif()

# The calibration as an ensemble: each iteration's runs shared out over the ranks, np 2 = np 1.
if(CCNBD_MPIRUN AND CCNBD_PYTHON3)
  add_test(NAME cli.dem_calibrate_np1_np2
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_ensemble.sh $<TARGET_FILE:ccnbd>
                   ${CCNBD_MPIRUN} ${work}/calibrate_ensemble ${data} ${CCNBD_PYTHON3})
  set_tests_properties(cli.dem_calibrate_np1_np2 PROPERTIES TIMEOUT 600
                       PASS_REGULAR_EXPRESSION "np 1 = np 2: 1 iterations, the same material")
endif()

# The report as an ensemble: under mpirun the ranks share out the specimens' stages, np 2 = np 1.
if(CCNBD_MPIRUN AND CCNBD_PYTHON3)
  add_test(NAME cli.report_np1_np2
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_ensemble.sh $<TARGET_FILE:ccnbd>
                   ${CCNBD_MPIRUN} ${work}/report_ensemble ${data}
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/ccnbd-tiny.toml
                   ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py ${CCNBD_PYTHON3})
  set_tests_properties(cli.report_np1_np2 PROPERTIES TIMEOUT 600
                       PASS_REGULAR_EXPRESSION "check_report: same, 6 cells")
endif()

# The shipped table in use: ccnbd kic --ystar-table on the Dazhou specimens (inside the range) and
# on a specimen outside it (flagged with its nearest valid geometry, no table K_IC), and a lab's
# own file through the report with no reference file beside it (tests/cli/data/lab/).
set(ystar_table ${data}/ccnbd-ystar-table.csv)
ccnbd_cli_test(kic_ystar_table RC 0 OUT "C-8 +table +1\\.1[0-9]+ +0\\.7[0-9].*C-8 +table_uv +1\\.1"
               FILE ${work}/kic_ystar_table/kic.json
               CMD kic --specimens ${data}/dazhou-ccnbd.csv --ystar-table ${ystar_table}
                   --validity ${data}/isrm-ccnbd-validity.csv --json ${work}/kic_ystar_table/kic.json)
ccnbd_cli_test(kic_ystar_table_outside RC 0
               OUT "specimen X-1 is outside the Y\\* table's range \\(alpha1 = 0\\.85 outside \\[0\\.4[0-9]*, 0\\.8\\]\\); nearest valid geometry alpha0 = 0\\.2000, alpha1 = 0\\.8000, alphaB = 0\\.9000"
               CMD kic --specimens ${CMAKE_CURRENT_SOURCE_DIR}/data/lab/outside.csv
                   --ystar-table ${ystar_table} --validity ${data}/isrm-ccnbd-validity.csv)
ccnbd_cli_test(report_lab_file_no_reference RC 0
               OUT "wrote .*report.html"
               FILE ${work}/report_lab_file_no_reference/out/report.md
               CMD report --specimens ${CMAKE_CURRENT_SOURCE_DIR}/data/lab/lab-ccnbd.csv
                   --methods table --ystar-table ${ystar_table}
                   --isrm-validity ${data}/isrm-ccnbd-validity.csv --out out --no-png)
add_test(NAME cli.report_lab_file_says_no_reference
         COMMAND grep -c "No reference K_IC (no reference file)"
                 ${work}/report_lab_file_no_reference/out/report.md)
set_tests_properties(cli.report_lab_file_says_no_reference PROPERTIES
                     DEPENDS cli.report_lab_file_no_reference PASS_REGULAR_EXPRESSION "^1")
ccnbd_cli_test(report_table_needs_validity RC 2
               OUT "--ystar-table: needs the validity range the table was built on"
               NOFILE ${work}/report_table_needs_validity/out/report
               CMD report --specimens ${CMAKE_CURRENT_SOURCE_DIR}/data/lab/lab-ccnbd.csv
                   --methods table --ystar-table ${ystar_table} --out out)
