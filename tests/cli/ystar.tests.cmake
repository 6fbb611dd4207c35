# ccnbd ystar under mpirun: the alpha-parallel mode (each rank solves whole crack lengths) gives
# the 1-rank curve exactly (each solve is the same 1-rank solve). Coarse mesh, 2 crack lengths.
# The distributed mode (ystar.mpi_mode = solve: every solve on a fullydistributed triangulation
# split over the 2 ranks, distributed AMG) gives the 1-rank curve to 1e-8 with both backends:
# both solved to 1e-10, whose residual moves J by ~1e-9.
find_program(CCNBD_MPIRUN NAMES mpirun mpiexec)
if(CCNBD_MPIRUN AND CCNBD_PYTHON3)
  set(ys_args -q ystar -s ${data}/dazhou-ccnbd.csv --specimen C-8 --no-vtu
      --set ystar.n_alpha=2 --set ystar.alpha_min=0.5 --set ystar.alpha_max=0.56
      --set mesh.h_front=1.2e-3 --set mesh.h_global=8e-3)
  list(JOIN ys_args " " ys_line)
  add_test(NAME cli.ystar_mpi_alphas_equal_serial
           COMMAND sh -c "set -e; rm -rf ${work}/ystar_mpi; \
$<TARGET_FILE:ccnbd> ${ys_line} -o ${work}/ystar_mpi/np1; \
${CCNBD_MPIRUN} --allow-run-as-root --oversubscribe -np 2 $<TARGET_FILE:ccnbd> ${ys_line} \
--set ystar.mpi_mode=alphas -o ${work}/ystar_mpi/np2; \
${CCNBD_PYTHON3} -c \"import json,sys; a=json.load(open('${work}/ystar_mpi/np1/ystar.json')); \
b=json.load(open('${work}/ystar_mpi/np2/ystar.json')); \
assert b['mpi_mode']=='alphas' and b['mpi_ranks']==2, b['mpi_mode']; \
d=[abs(p['Y_energy']/q['Y_energy']-1) for p,q in zip(a['curve'],b['curve'])]; \
assert len(a['curve'])==len(b['curve'])==2 and max(d)<1e-12, d; print('max rel diff', max(d))\"")
  foreach(solver ml gamg)
    add_test(NAME cli.ystar_mpi_solve_equals_serial_${solver}
             COMMAND sh -c "set -e; w=${work}/ystar_mpi_solve_${solver}; rm -rf $w; \
$<TARGET_FILE:ccnbd> ${ys_line} --set fem.rel_tol=1e-10 --set fem.solver=${solver} -o $w/np1; \
${CCNBD_MPIRUN} --allow-run-as-root --oversubscribe -np 2 $<TARGET_FILE:ccnbd> ${ys_line} \
--set fem.rel_tol=1e-10 --set fem.solver=${solver} --set ystar.mpi_mode=solve -o $w/np2; \
${CCNBD_PYTHON3} -c \"import json,sys; a=json.load(open('$w/np1/ystar.json')); \
b=json.load(open('$w/np2/ystar.json')); \
assert b['mpi_mode']=='solve' and b['mpi_ranks']==2, b['mpi_mode']; \
d=[abs(p[k]/q[k]-1) for p,q in zip(a['curve'],b['curve']) for k in ('Y_energy','Y_mid','Y_meanK','Y_compliance')]; \
assert len(a['curve'])==len(b['curve'])==2 and max(d)<1e-8 and max(d)>0, d; print('max rel diff', max(d))\"")
  endforeach()
endif()
