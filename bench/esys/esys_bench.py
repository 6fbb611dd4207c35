#!/usr/bin/env python3
"""Speed benchmark of ESyS-Particle 2.3.5 on a bonded-particle packing (LSMGeometry .geo).

LAUNCH (ESyS-Particle 2.3.5, Debian package esys-particle, Open MPI 4.1):

    mpirun --allow-run-as-root --oversubscribe --bind-to none --mca mpi_yield_when_idle 1 \
        -np $((W+1)) esysparticle bench/esys/esys_bench.py --geo FILE --workers W [--steps N] [...]

  ESyS 2.3.5 does not spawn its workers: the MPI job must have exactly W+1 ranks
  (rank 0 runs this script in esysparticle's embedded Python, ranks 1..W are the
  workers); LsmMpi(numWorkerProcesses=W) aborts with "wrong number of processes !!
  aborting" otherwise.  --allow-run-as-root is needed as root; --oversubscribe is
  needed when W+1 exceeds the cores (rank 0 is a mostly idle master, but it is a
  process).  --bind-to none --mca mpi_yield_when_idle 1: the master and the workers
  wait in MPI every step; Open MPI's default busy polling (and core pinning at
  np <= 2) let the waiting ranks steal the cores from the working ones when the
  ranks (plus other load) exceed the cores -- on the 2-core test machine the
  default flags made 1 worker ~5x slower.  On a machine with >= W+1 free cores the
  two flags can be dropped (--mpirun-args).

  Shortcut: run this file with any python3 (no MPI environment) and it re-executes
  itself under the command above (see --mpirun, --mpirun-args, --print-launch):

    python3 bench/esys/esys_bench.py --geo FILE --workers W --steps N

MODEL: RotSphere particles read with LsmMpi.readGeometry; RotBondPrms bonds (one
group per connection tag in the file, same parameters) between the listed pairs;
RotFrictionPrms frictional contacts between touching particles, excluded for
bonded pairs (createExclusion); no gravity; optional LocalDamping/RotLocalDamping
and/or viscous Damping/RotDamping (off by default).  Stiffnesses and strengths are
ESyS's scaled ("scaling=True") moduli/stresses: per bond k_n = normalK*R_eff^2/L
with R_eff = L/2 (mean-radius scaling) and L = the initial centre distance,
breaking force = normalBrkForce*R_eff^2 (see GEOMETRY_FORMAT.md, "Notes").
Units are whatever the .geo uses; the defaults are SI (m, kg, s, Pa).

LOADING: every particle gets an initial random translational velocity, each
component drawn from N(0, v0^2) (--v0, seeded --seed), no angular velocity, set
with one setParticleVelocity call per particle (set-up, not timed).  Neighbouring
particles move relative to each other, so every bond carries force from the
first step on (checked: the summed bond potential energy is printed).

TIMING: --warmup steps are run first with runTimeStep() (not timed; they also
build the contact lists).  Then only sim.run() for --steps steps is timed
(wall clock around the call; it includes ESyS's run-end worker shutdown, and one
SUM field save at its last step).  Output, one machine-readable line:

  esys: particles P bonds B steps N workers W wall_s T particle_steps_per_s X bond_updates_per_s Y

with B = the number of bonds ESyS holds at the end of the warm-up (the "count"
field of the bond groups), X = P*N/T, Y = B*N/T.  Lines starting with "#" are
informational; ESyS itself also prints "----TIME STEP" and "constructing
FieldMaster" lines, so grep for '^esys:'.

PITFALLS (ESyS 2.3.5 as installed):
  * LsmMpi.run() ends with the workers' shutdown: call it once, last.  A second
    run(), or sim.exit() after run(), hangs the job.
  * A rotational bond is stress-free at centre distance r1+r2, not at its initial
    distance: bonded pairs in the .geo must touch (the script warns otherwise).
  * createInteractionGroup(RotBondPrms) returns None (no bond-group object), so the
    bond count comes from an InteractionScalarFieldSaverPrms "count"/"SUM" saver.
  * With the default --v0 and --verlet-dist the particles move far less than the
    Verlet distance, so the timed steps contain no neighbour-list rebuild.
"""
import argparse
import math
import os
import random
import shlex
import shutil
import subprocess
import sys
import tempfile
import time


# ----------------------------------------------------------------------------- arguments
def parse_args(argv):
    ap = argparse.ArgumentParser(
        description="Time ESyS-Particle 2.3.5 stepping on a bonded .geo packing.",
        formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    ap.add_argument("--geo", required=True, help="LSMGeometry 1.2 file (see GEOMETRY_FORMAT.md)")
    ap.add_argument("--steps", type=int, default=1000, help="timed time steps")
    ap.add_argument("--warmup", type=int, default=10, help="untimed steps before the timed run (>=1)")
    ap.add_argument("--workers", type=int, default=1, help="ESyS worker processes (MPI ranks = W+1)")
    ap.add_argument("--mpi-dims", default=None,
                    help="worker grid 'nx,ny,nz' (product = W; default: all W along the longest box axis)")
    ap.add_argument("--dt", type=float, default=None,
                    help="time step; default dt-safety*sqrt(m_min/k_max), k = normalK*R_max/2")
    ap.add_argument("--dt-safety", type=float, default=0.1, help="factor for the automatic dt")
    ap.add_argument("--density", type=float, default=2650.0, help="particle density")
    # bonds (RotBondPrms, scaling=True: stiffness moduli and breaking stresses)
    ap.add_argument("--bond-normal-k", type=float, default=20e9, help="RotBondPrms normalK (bond Young's modulus)")
    ap.add_argument("--bond-shear-k", type=float, default=8e9, help="RotBondPrms shearK")
    ap.add_argument("--bond-torsion-k", type=float, default=None, help="RotBondPrms torsionK (default = shearK)")
    ap.add_argument("--bond-bending-k", type=float, default=None, help="RotBondPrms bendingK (default = normalK)")
    ap.add_argument("--bond-tensile", type=float, default=10e6, help="RotBondPrms normalBrkForce (tensile strength)")
    ap.add_argument("--bond-shear", type=float, default=30e6, help="RotBondPrms shearBrkForce (shear strength)")
    ap.add_argument("--unbreakable", action="store_true",
                    help="set all four bond strengths to 1e300 (bonds are still evaluated, never break)")
    ap.add_argument("--bond-torsion-strength", type=float, default=None,
                    help="RotBondPrms torsionBrkForce (default = shear strength)")
    ap.add_argument("--bond-bending-strength", type=float, default=None,
                    help="RotBondPrms bendingBrkForce (default = tensile strength)")
    # contacts (RotFrictionPrms, scaling=True)
    ap.add_argument("--contact-normal-k", type=float, default=20e9, help="RotFrictionPrms normalK")
    ap.add_argument("--contact-shear-k", type=float, default=8e9, help="RotFrictionPrms shearK")
    ap.add_argument("--friction", type=float, default=0.6, help="RotFrictionPrms dynamicMu")
    ap.add_argument("--static-friction", type=float, default=None, help="RotFrictionPrms staticMu (default = --friction)")
    # damping
    ap.add_argument("--local-damping", type=float, default=0.0,
                    help="LocalDampingPrms + RotLocalDampingPrms viscosity (0 = none)")
    ap.add_argument("--viscous-damping", type=float, default=0.0,
                    help="DampingPrms('Damping') + RotDampingPrms viscosity (0 = none)")
    # loading
    ap.add_argument("--init", choices=["random", "none"], default="random",
                    help="initial condition: random particle velocities, or none (all at rest)")
    ap.add_argument("--v0", type=float, default=0.01, help="std. dev. of each initial velocity component")
    ap.add_argument("--seed", type=int, default=12345)
    # neighbour search
    ap.add_argument("--grid-spacing", type=float, default=None, help="default 2.5*R_max (ESyS needs > 2*R_max)")
    ap.add_argument("--verlet-dist", type=float, default=None, help="default 0.2*R_min")
    # launcher
    ap.add_argument("--mpirun", default="mpirun", help="launcher mode: mpirun executable")
    ap.add_argument("--mpirun-args",
                    default="--allow-run-as-root --oversubscribe --bind-to none --mca mpi_yield_when_idle 1",
                    help="launcher mode: extra mpirun arguments")
    ap.add_argument("--esysparticle", default="esysparticle", help="launcher mode: esysparticle executable")
    ap.add_argument("--print-launch", action="store_true", help="launcher mode: print the command and stop")
    ap.add_argument("--keep-files", action="store_true", help="keep ESyS field-saver files (printed dir)")
    a = ap.parse_args(argv)
    if a.workers < 1 or a.steps < 1 or a.warmup < 1:
        ap.error("--workers, --steps and --warmup must be >= 1")
    return a


# ----------------------------------------------------------------------------- geometry
def _tokens(f):
    for line in f:
        for t in line.split():
            yield t


def read_geo(path):
    """Parse the LSMGeometry header, particles and connections (same token rules as ESyS)."""
    g = {}
    with open(path) as f:
        tk = _tokens(f)
        ftype = next(tk)
        if ftype != "LSMGeometry":
            raise SystemExit("%s: expected 'LSMGeometry', got %r" % (path, ftype))
        g["version"] = float(next(tk))
        if g["version"] not in (1.1, 1.2):
            raise SystemExit("%s: ESyS 2.3.5 reads LSMGeometry 1.1 or 1.2, got %s" % (path, g["version"]))
        if next(tk) != "BoundingBox":
            raise SystemExit("%s: expected BoundingBox" % path)
        bb = [float(next(tk)) for _ in range(6)]
        g["bbox"] = (bb[:3], bb[3:])
        if next(tk) != "PeriodicBoundaries":
            raise SystemExit("%s: expected PeriodicBoundaries" % path)
        g["periodic"] = [int(next(tk)) for _ in range(3)]
        g["is2d"] = True  # 1.1 files are 2-D in ESyS
        if g["version"] >= 1.2:
            if next(tk) != "Dimension":
                raise SystemExit("%s: expected Dimension" % path)
            g["is2d"] = next(tk) in ("2D", "2d")
        t = next(tk)
        while t != "BeginParticles":
            t = next(tk)
        ptype = next(tk)
        if ptype != "Simple":
            raise SystemExit("%s: particle type must be 'Simple', got %r" % (path, ptype))
        n = int(next(tk))
        ids = []
        pos = {}
        rmin, rmax = float("inf"), 0.0
        lo = [float("inf")] * 3
        hi = [-float("inf")] * 3
        for _ in range(n):
            x, y, z, r = float(next(tk)), float(next(tk)), float(next(tk)), float(next(tk))
            pid = int(next(tk))
            ids.append(pid)
            pos[pid] = (x, y, z, r)
            next(tk)  # particle tag
            rmin, rmax = min(rmin, r), max(rmax, r)
            for k, v in enumerate((x, y, z)):
                lo[k] = min(lo[k], v - r)
                hi[k] = max(hi[k], v + r)
        g["ids"], g["rmin"], g["rmax"], g["plo"], g["phi"] = ids, rmin, rmax, lo, hi
        if len(pos) != n:
            raise SystemExit("%s: particle ids are not unique" % path)
        tags = {}
        nb = 0
        gap_max = 0.0  # max |d - (r1+r2)| / (r1+r2) over the bonds
        missing = 0
        try:
            t = next(tk)
            while t != "BeginConnect":
                t = next(tk)
            nb = int(next(tk))
            for _ in range(nb):
                i, j = int(next(tk)), int(next(tk))
                tag = int(next(tk))
                tags[tag] = tags.get(tag, 0) + 1
                if i in pos and j in pos:
                    p, q = pos[i], pos[j]
                    d = math.sqrt((p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2 + (p[2] - q[2]) ** 2)
                    gap_max = max(gap_max, abs(d - p[3] - q[3]) / (p[3] + q[3]))
                else:
                    missing += 1
        except StopIteration:
            raise SystemExit("%s: no complete BeginConnect section (ESyS requires one, even with 0 bonds)" % path)
        g["nbonds"], g["bond_tags"], g["bond_gap_max"], g["bond_missing"] = nb, tags, gap_max, missing
    return g


# ----------------------------------------------------------------------------- launcher
def in_mpi_job():
    return any(k in os.environ for k in ("OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"))


def launch(a, argv):
    script = os.path.abspath(__file__)
    cmd = [a.mpirun] + shlex.split(a.mpirun_args) + ["-np", str(a.workers + 1), a.esysparticle, script] + argv
    print("# launch: " + " ".join(shlex.quote(c) for c in cmd), flush=True)
    if a.print_launch:
        return 0
    return subprocess.call(cmd)


# ----------------------------------------------------------------------------- ESyS run
def read_sum(path):
    """Last value of an ESyS 'SUM' field-saver file, or None."""
    try:
        with open(path) as f:
            vals = [float(l.split()[-1]) for l in f if l.strip()]
        return vals[-1] if vals else None
    except (OSError, ValueError):
        return None


def run_esys(a):
    from esys.lsm import (LsmMpi, RotBondPrms, RotFrictionPrms, LocalDampingPrms, RotLocalDampingPrms,
                          DampingPrms, RotDampingPrms, InteractionScalarFieldSaverPrms)
    from esys.lsm.util import Vec3

    nranks = int(os.environ.get("OMPI_COMM_WORLD_SIZE", a.workers + 1))
    if nranks != a.workers + 1:
        raise SystemExit("esys_bench: MPI job has %d ranks, --workers %d needs %d (mpirun -np W+1)"
                         % (nranks, a.workers, a.workers + 1))

    t_setup = time.time()
    g = read_geo(a.geo)
    if g["is2d"]:
        raise SystemExit("esys_bench: %s is 2-D (LSMGeometry 1.1 or 'Dimension 2D'); want 3-D" % a.geo)
    P_file, B_file = len(g["ids"]), g["nbonds"]
    if g["bond_missing"]:
        print("# WARNING: %d connections name particle ids not in the file" % g["bond_missing"], flush=True)
    # ESyS's rotational bond is stress-free at centre distance r1+r2, not at the initial distance:
    # a bonded pair with a gap (or overlap) starts pre-stressed and breaks at once when
    # |d-(r1+r2)|/(r1+r2) > ~ tensile strength / normalK.
    if g["bond_gap_max"] > 0.1 * a.bond_tensile / a.bond_normal_k:
        print("# WARNING: bonded pairs are up to %.3g*(r1+r2) away from touching; ESyS bonds are stress-free "
              "only at d = r1+r2 and break at once beyond ~%.3g" % (g["bond_gap_max"], a.bond_tensile / a.bond_normal_k),
              flush=True)
    lo, hi = g["bbox"]
    for k in range(3):
        if g["plo"][k] < lo[k] or g["phi"][k] > hi[k]:
            print("# warning: particles reach outside the BoundingBox along axis %d" % k, flush=True)

    # worker grid
    if a.mpi_dims:
        dims = [int(v) for v in a.mpi_dims.split(",")]
        if len(dims) != 3 or dims[0] * dims[1] * dims[2] != a.workers:
            raise SystemExit("--mpi-dims must be 3 ints with product = --workers")
    else:
        ext = [hi[k] - lo[k] for k in range(3)]
        dims = [1, 1, 1]
        dims[ext.index(max(ext))] = a.workers

    kt = a.bond_torsion_k if a.bond_torsion_k is not None else a.bond_shear_k
    kb = a.bond_bending_k if a.bond_bending_k is not None else a.bond_normal_k
    st = a.bond_torsion_strength if a.bond_torsion_strength is not None else a.bond_shear
    sb = a.bond_bending_strength if a.bond_bending_strength is not None else a.bond_tensile
    if a.unbreakable:
        a.bond_tensile = a.bond_shear = st = sb = 1e300
    mus = a.static_friction if a.static_friction is not None else a.friction

    # time step: sqrt(m/k) of the lightest particle against the stiffest spring (scaled stiffness
    # k = K*R_eff^2/L with R_eff = L/2, L = 2R -> K*R/2)
    if a.dt is not None:
        dt = a.dt
    else:
        m_min = a.density * 4.0 / 3.0 * math.pi * g["rmin"] ** 3
        k_max = max(a.bond_normal_k, a.bond_shear_k, a.contact_normal_k, a.contact_shear_k) * g["rmax"] / 2.0
        dt = a.dt_safety * math.sqrt(m_min / k_max)
    grid = a.grid_spacing if a.grid_spacing is not None else 2.5 * g["rmax"]
    verlet = a.verlet_dist if a.verlet_dist is not None else 0.2 * g["rmin"]

    outdir = tempfile.mkdtemp(prefix="esys_bench_")
    sim = LsmMpi(numWorkerProcesses=a.workers, mpiDimList=dims)
    sim.initNeighbourSearch(particleType="RotSphere", gridSpacing=grid, verletDist=verlet)
    sim.setTimeStepSize(dt)
    total = a.warmup + a.steps
    sim.setNumTimeSteps(total)
    sim.readGeometry(a.geo)  # also sets the spatial domain from the BoundingBox line
    P = sim.getNumParticles()
    sim.setParticleDensity(0, 0, a.density)  # tag 0, mask 0: all particles

    bond_groups = []
    for tag in sorted(g["bond_tags"]):
        name = "bonds_%d" % tag
        sim.createInteractionGroup(RotBondPrms(
            name=name, normalK=a.bond_normal_k, shearK=a.bond_shear_k, torsionK=kt, bendingK=kb,
            normalBrkForce=a.bond_tensile, shearBrkForce=a.bond_shear, torsionBrkForce=st,
            bendingBrkForce=sb, tag=tag, scaling=True, meanR_scaling=True))
        bond_groups.append(name)
    sim.createInteractionGroup(RotFrictionPrms(
        name="friction", normalK=a.contact_normal_k, dynamicMu=a.friction, staticMu=mus,
        shearK=a.contact_shear_k, scaling=True, rigid=False, meanR_scaling=True))
    for name in bond_groups:
        sim.createExclusion(name, "friction")
    if a.local_damping > 0.0:
        sim.createInteractionGroup(LocalDampingPrms(name="localdamp", viscosity=a.local_damping))
        sim.createInteractionGroup(RotLocalDampingPrms(name="rotlocaldamp", viscosity=a.local_damping))
    if a.viscous_damping > 0.0:
        sim.createInteractionGroup(DampingPrms(type="Damping", name="damp", viscosity=a.viscous_damping,
                                               maxIterations=100))
        sim.createInteractionGroup(RotDampingPrms(name="rotdamp", viscosity=a.viscous_damping, maxIterations=100))

    # field savers (SUM over all interactions of a group): bond count at the end of the warm-up and
    # at the end of the run, bond and contact potential energy, contact count at the end
    def saver(group, field, step):
        fn = os.path.join(outdir, "%s_%s_%d.txt" % (group, field, step))
        sim.createFieldSaver(InteractionScalarFieldSaverPrms(group, field, fn, "SUM", step, step, 1))
        return fn
    f_count0 = [saver(n, "count", a.warmup) for n in bond_groups]
    f_count1 = [saver(n, "count", total) for n in bond_groups]
    f_epot0 = [saver(n, "potential_energy", a.warmup) for n in bond_groups]
    f_epot1 = [saver(n, "potential_energy", total) for n in bond_groups]
    f_ccount = saver("friction", "count", total)

    if a.init == "random":
        rng = random.Random(a.seed)
        for pid in g["ids"]:
            sim.setParticleVelocity(pid, Vec3(rng.gauss(0.0, a.v0), rng.gauss(0.0, a.v0), rng.gauss(0.0, a.v0)))

    for _ in range(a.warmup):
        sim.runTimeStep()
    t_setup = time.time() - t_setup

    t0 = time.perf_counter()
    sim.run()  # steps warmup .. total-1, then ESyS's run end
    T = time.perf_counter() - t0

    def total_of(files):
        vals = [read_sum(f) for f in files]
        return None if any(v is None for v in vals) else sum(vals)
    b0, b1 = total_of(f_count0), total_of(f_count1)
    e0, e1 = total_of(f_epot0), total_of(f_epot1)
    cc = read_sum(f_ccount)
    B = int(round(b0)) if b0 is not None else B_file
    N = a.steps

    print("# geo %s: particles %d (ESyS %d) bonds %d, tags %s" % (a.geo, P_file, P, B_file, g["bond_tags"]))
    print("# max bond |d-(r1+r2)|/(r1+r2) in file: %.3g" % g["bond_gap_max"])
    print("# dt %.6g  grid %.6g  verlet %.6g  mpiDims %s  R %.6g..%.6g  setup_s %.3f"
          % (dt, grid, verlet, dims, g["rmin"], g["rmax"], t_setup))
    print("# ESyS bonds after warm-up %s, at end %s; bond E_pot after warm-up %s, at end %s; touching contacts at end %s"
          % (b0, b1, e0, e1, cc))
    if b0 is not None and int(round(b0)) != B_file:
        print("# WARNING: ESyS holds %d bonds after the warm-up, file lists %d" % (int(round(b0)), B_file))
    if b0 is not None and b1 is not None and b1 < b0:
        print("# WARNING: %d bonds broke during the timed run" % int(round(b0 - b1)))
    if a.init != "none" and B > 0 and not (e1 and e1 > 0.0):
        print("# WARNING: bonds carry no energy at the end of the run")
    print("esys: particles %d bonds %d steps %d workers %d wall_s %.6f particle_steps_per_s %.6g "
          "bond_updates_per_s %.6g" % (P, B, N, a.workers, T, P * N / T, B * N / T), flush=True)
    if a.keep_files:
        print("# field-saver files kept in " + outdir)
    else:
        shutil.rmtree(outdir, ignore_errors=True)
    # no sim.exit(): run() already ended the workers; a second end hangs


def main():
    argv = sys.argv[1:]
    a = parse_args(argv)
    if not in_mpi_job():
        sys.exit(launch(a, argv))
    run_esys(a)


if __name__ == "__main__":
    main()
