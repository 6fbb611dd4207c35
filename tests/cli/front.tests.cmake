# ccnbd front (fem/curved_front.hpp, fem/isok.hpp): help, a straight polyline front on a coarse
# mesh (~10 s), and the errors: a front outside the ligament, an iso-K range outside the chevron.
set(front_data ${PROJECT_SOURCE_DIR}/tests/meshes/data)
ccnbd_cli_test(front_help RC 0 OUT "ystar.*stages.*isok" CMD front --help)
ccnbd_cli_test(front_ystar_help RC 0 OUT "--specimens.*--front" CMD front ystar --help)
ccnbd_cli_test(front_ystar_straight RC 0
               OUT "C-8: curved front \\(eighth model\\), area [0-9.]+ mm\\^2 \\(alpha_eq 0\\.5000\\): Y\\*_energy = 1\\.[01]"
               FILE ${work}/front_ystar_straight/out/front_K.csv
               CMD front ystar --specimens ${data}/dazhou-ccnbd.csv --specimen C-8
                   --front ${front_data}/front-straight-c8-alpha0.5.csv --out ${work}/front_ystar_straight/out
                   --set mesh.h_front=1.2e-3 --set mesh.h_global=8e-3)
ccnbd_cli_test(front_outside_ligament RC 2
               OUT "front-leaves-ligament.csv: front point 1 .* leaves the ligament"
               NOFILE ${work}/front_outside_ligament/out/meshes
               CMD front ystar --specimens ${data}/dazhou-ccnbd.csv --specimen C-8
                   --front ${front_data}/front-leaves-ligament.csv --out ${work}/front_outside_ligament/out)
ccnbd_cli_test(front_isok_bad_alpha RC 2 OUT "iso-K: alpha = 0\\.1 must lie in \\(alpha0, alpha1\\)"
               NOFILE ${work}/front_isok_bad_alpha/out/isok
               CMD front isok --specimens ${data}/dazhou-ccnbd.csv --specimen C-8
                   --set isok.alpha_min=0.1 --out ${work}/front_isok_bad_alpha/out)
ccnbd_cli_test(front_unknown_specimen RC 2 OUT "--specimen: value 'C-99' is not in .*valid: C-1, C-8"
               CMD front ystar --specimens ${data}/dazhou-ccnbd.csv --specimen C-99
                   --front ${front_data}/front-straight-c8-alpha0.5.csv --out ${work}/front_unknown_specimen/out)
# `ccnbd ystar --front FILE` is the same command as `ccnbd front ystar`.
ccnbd_cli_test(ystar_front_alias_outside_ligament RC 2
               OUT "front-leaves-ligament.csv: front point 1 .* leaves the ligament"
               NOFILE ${work}/ystar_front_alias_outside_ligament/out/meshes
               CMD ystar --specimens ${data}/dazhou-ccnbd.csv --specimen C-8
                   --front ${front_data}/front-leaves-ligament.csv --out ${work}/ystar_front_alias_outside_ligament/out)
ccnbd_cli_test(ystar_front_needs_specimen RC 2 OUT "--front: needs --specimen"
               CMD ystar --specimens ${data}/dazhou-ccnbd.csv
                   --front ${front_data}/front-leaves-ligament.csv --out ${work}/ystar_front_needs_specimen/out)
# The DEM's critical front of the coarse C-8 scene has run past a1 to the disc faces: it is
# meshed (quarter model, not symmetric), solved and its K_IC written (coarse mesh, ~10-30 s).
ccnbd_cli_test(front_ystar_dem_past_alpha1 RC 0
               OUT "C-8: curved front \\(quarter model\\), area [0-9.]+ mm\\^2 \\(alpha_eq 0\\.(7[3-9]|[89][0-9])[0-9]*\\): Y\\*_energy = [0-9.]+"
               FILE ${work}/front_ystar_dem_past_alpha1/out/front_ystar.json
               CMD front ystar --specimens ${data}/dazhou-ccnbd.csv --specimen C-8
                   --front ${front_data}/front-dem-c8-coarse-peak.csv --out ${work}/front_ystar_dem_past_alpha1/out
                   --set mesh.h_front=1.2e-3 --set mesh.h_global=8e-3)
