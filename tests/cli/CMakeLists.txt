# The ccnbd command line: help texts, exit codes, messages, and no output after a failure.
set(data ${PROJECT_SOURCE_DIR}/data)
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)

function(ccnbd_cli_test name)
  cmake_parse_arguments(T "" "RC;OUT;FILE;NOFILE" "CMD" ${ARGN})
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:ccnbd>;${T_CMD}" -DEXPECT_RC=${T_RC}
                   "-DEXPECT_OUT=${T_OUT}" -DEXPECT_FILE=${T_FILE} -DNO_FILE=${T_NOFILE}
                   -DWORKDIR=${work}/${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
endfunction()

ccnbd_cli_test(help RC 0 OUT "geometry.*kic.*dem" CMD --help)
ccnbd_cli_test(no_command RC nonzero OUT "subcommand" CMD)
ccnbd_cli_test(kic_help RC 0 OUT "Y\\*_min.*--specimens.*--json" CMD kic --help)
ccnbd_cli_test(kic_dazhou RC 0 OUT "C-35 +wang2013 +1.092 +0.7" FILE ${work}/kic_dazhou/kic.json
               CMD kic --specimens ${data}/dazhou-ccnbd.csv --json ${work}/kic_dazhou/kic.json)
ccnbd_cli_test(kic_bad_radius RC 2
               OUT "bad_radius.csv:3: field 'R_mm': value -36.9 is out of range \\(valid range \\(0, inf\\) mm\\)"
               NOFILE ${work}/kic_bad_radius/kic.json
               CMD kic --specimens ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_radius.csv
                   --json ${work}/kic_bad_radius/kic.json)
ccnbd_cli_test(kic_missing_file RC nonzero OUT "does not exist"
               CMD kic --specimens ${work}/none.csv)
ccnbd_cli_test(geometry_dazhou RC 0 OUT "C-8.*saw radius Rs = 29\\.9[0-9]* mm|C-8.*saw radius Rs = 30\\.0[0-9]* mm"
               FILE ${work}/geometry_dazhou/g.json
               CMD geometry --specimens ${data}/dazhou-ccnbd.csv --json ${work}/geometry_dazhou/g.json)
ccnbd_cli_test(geometry_bad RC 2 OUT "a0 = 30 mm must be smaller than a1 = 20 mm"
               CMD geometry --R 36.9 --B 30 --a0 30 --a1 20)
ccnbd_cli_test(dem_material_defaults RC 0 OUT "tensile_strength = 20500000"
               CMD dem material)
ccnbd_cli_test(dem_material_table2 RC 0 OUT "wrote .*used.toml"
               FILE ${work}/dem_material_table2/used.toml
               CMD dem material --material ${data}/materials/dazhou-sandstone-table2.toml
                   --out ${work}/dem_material_table2/used.toml)
ccnbd_cli_test(gmethod_help RC 0 OUT "G-method.*--E.*--nu" CMD gmethod --help)
ccnbd_cli_test(gmethod_no_dir RC nonzero OUT "does not exist|Directory does not exist"
               CMD gmethod ${work}/no-such-run --E 3.66 --nu 0.28)
ccnbd_cli_test(gmethod_bad_nu RC nonzero OUT "--nu"
               CMD gmethod ${CMAKE_CURRENT_SOURCE_DIR} --E 3.66 --nu 0.7)
ccnbd_cli_test(gmethod_no_energy RC 2 OUT "ae_events.csv: cannot open"
               NOFILE ${work}/gmethod_no_energy/out/gmethod.json
               CMD gmethod ${CMAKE_CURRENT_SOURCE_DIR} --E 3.66 --nu 0.28 --specimens ${data}/dazhou-ccnbd.csv
                   --specimen C-8 --out ${work}/gmethod_no_energy/out)

# ccnbd mesh (meshes/): the default 1/8 STCA mesh, a straight polyline front, errors write nothing.
set(mesh_data ${PROJECT_SOURCE_DIR}/tests/meshes/data)
ccnbd_cli_test(mesh_eighth RC 0 OUT "C-8: eighth model, straight crack: .* tets"
               FILE ${work}/mesh_eighth/out/ccnbd.json
               CMD mesh --specimens ${data}/dazhou-ccnbd.csv --specimen C-8 --model eighth
                   --crack-length-alpha 0.5 --h-front 1 --h-global 8 --out ${work}/mesh_eighth/out)
ccnbd_cli_test(mesh_front_csv RC 0 OUT "polyline crack: .*front length 5\\.00099 mm"
               FILE ${work}/mesh_front_csv/out/c8.msh
               CMD mesh --specimens ${data}/dazhou-ccnbd.csv --specimen C-8 --h-front 1
                   --front ${mesh_data}/front-straight-c8-alpha0.5.csv --out ${work}/mesh_front_csv/out
                   --name c8)
ccnbd_cli_test(mesh_front_leaves_ligament RC 2 OUT "front-leaves-ligament.csv: front point 1 .* leaves the ligament"
               NOFILE ${work}/mesh_front_leaves_ligament/out/ccnbd
               CMD mesh --specimens ${data}/dazhou-ccnbd.csv --specimen C-8
                   --front ${mesh_data}/front-leaves-ligament.csv --out ${work}/mesh_front_leaves_ligament/out)
ccnbd_cli_test(mesh_bad_alpha RC 2 OUT "crack length a = 33\\.21 mm must lie strictly between a0"
               NOFILE ${work}/mesh_bad_alpha/out/ccnbd
               CMD mesh --specimens ${data}/dazhou-ccnbd.csv --specimen C-8 --crack-length-alpha 0.9
                   --out ${work}/mesh_bad_alpha/out)
ccnbd_cli_test(mesh_wide_kerf RC 2 OUT "kerf_width = 12 mm is out of range"
               NOFILE ${work}/mesh_wide_kerf/out/ccnbd
               CMD mesh --specimens ${data}/dazhou-ccnbd.csv --specimen C-8 --crack-length-alpha 0.5
                   --kerf-width 12 --out ${work}/mesh_wide_kerf/out)
ccnbd_cli_test(mesh_unknown_specimen RC 2 OUT "--specimen: value 'C-99' is not in .*valid: C-1, C-8"
               CMD mesh --specimens ${data}/dazhou-ccnbd.csv --specimen C-99 --notch
                   --out ${work}/mesh_unknown_specimen/out)
ccnbd_cli_test(report_dazhou RC 0 OUT "wrote .*report.html" FILE ${work}/report_dazhou/out/report.html
               CMD report --specimens ${data}/dazhou-ccnbd.csv --out ${work}/report_dazhou/out
                   --methods isrm,wang2013)
ccnbd_cli_test(report_unknown_method RC 2 OUT "--methods: unknown method 'fem' \\(valid: isrm, wang2013"
               NOFILE ${work}/report_unknown_method/out
               CMD report --specimens ${data}/dazhou-ccnbd.csv --out ${work}/report_unknown_method/out
                   --methods isrm,fem)
ccnbd_cli_test(report_bad_row RC 2 OUT "bad_radius.csv:3: field 'R_mm'"
               NOFILE ${work}/report_bad_row/out
               CMD report --specimens ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_radius.csv
                   --reference ${data}/reference-kic.csv --out ${work}/report_bad_row/out)
ccnbd_cli_test(dem_run_help RC 0 OUT "force_displacement.csv.*--out.*--threads.*--resume"
               CMD dem run --help)
ccnbd_cli_test(dem_run_empty_scene RC 2 OUT "empty-scene.toml: the scene names no specimen"
               NOFILE ${work}/dem_run_empty_scene/out
               CMD dem run ${CMAKE_CURRENT_SOURCE_DIR}/data/empty-scene.toml --out ${work}/dem_run_empty_scene/out)
ccnbd_cli_test(dem_run_missing_scene RC nonzero OUT "does not exist"
               CMD dem run ${work}/none.toml --out ${work}/dem_run_missing_scene)
ccnbd_cli_test(ystar_help RC 0 OUT "Y\\*\\(alpha\\).*--specimens.*--convergence" CMD ystar --help)
ccnbd_cli_test(ystar_unknown_specimen RC 2 OUT "--specimen: value 'C-99' is not in .*valid: C-1, C-8"
               NOFILE ${work}/ystar_unknown_specimen/out
               CMD ystar --specimens ${data}/dazhou-ccnbd.csv --specimen C-99
                   --out ${work}/ystar_unknown_specimen/out)
ccnbd_cli_test(ystar_bad_solver RC 2 OUT "fem.solver.*hypre"
               NOFILE ${work}/ystar_bad_solver/out
               CMD ystar --specimens ${data}/dazhou-ccnbd.csv --specimen C-8 --set fem.solver=hypre
                   --out ${work}/ystar_bad_solver/out)
# issue 29: the FEM's PETSc backend is linked, not only its version string
add_test(NAME cli.ccnbd_links_petsc
         COMMAND sh -c "ldd $<TARGET_FILE:ccnbd> | grep -q libpetsc")
ccnbd_cli_test(ystar_bad_set RC 2 OUT "--set 'n_alpha': expected key=value"
               NOFILE ${work}/ystar_bad_set/out
               CMD ystar --specimens ${data}/dazhou-ccnbd.csv --specimen C-8 --set n_alpha
                   --out ${work}/ystar_bad_set/out)
ccnbd_cli_test(validate_help RC 0 OUT "penny-shaped crack.*--level" CMD validate --help)

# Each part may keep its CLI tests in tests/cli/<part>.tests.cmake (uses ccnbd_cli_test above).
# python3 runs the checkers of some parts (check_report.py, scripts/check-multires.py, the ystar
# MPI comparison); the tests that need it are left out where it is missing.
find_program(CCNBD_PYTHON3 python3)
file(GLOB cli_test_parts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.tests.cmake)
foreach(part ${cli_test_parts})
  include(${part})
endforeach()
