#!/usr/bin/env python3
"""Write a tiny bonded test packing in ESyS-Particle LSMGeometry 1.2 format.

A simple-cubic lattice of NX x NY x NZ touching spheres (radius R, spacing 2R),
with a bond (connection) between every pair of nearest neighbours.  Each
bonded pair touches exactly (distance r1 + r2), so the bonds start stress
free.  See GEOMETRY_FORMAT.md for the format.

    python3 make_test_geo.py out.geo [--n 10] [--radius 1e-3] [--bond-tag 1] [--drop-bonds 0.2]

Particle ids are 0 .. N-1, particle tags are 0, connection tags are --bond-tag.
"""
import argparse


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out", help="output .geo file")
    ap.add_argument("--n", type=int, default=10, help="spheres per edge (NX=NY=NZ)")
    ap.add_argument("--nx", type=int, help="override NX")
    ap.add_argument("--ny", type=int, help="override NY")
    ap.add_argument("--nz", type=int, help="override NZ")
    ap.add_argument("--radius", type=float, default=1.0e-3, help="sphere radius")
    ap.add_argument("--bond-tag", type=int, default=1, help="tag of every connection")
    ap.add_argument("--drop-bonds", type=float, default=0.0,
                    help="leave out this fraction of the nearest-neighbour bonds (seeded), so that those "
                         "touching pairs interact by frictional contact instead")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--margin", type=float, default=None,
                    help="bounding-box margin around the spheres (default 2*radius)")
    a = ap.parse_args()
    nx, ny, nz = a.nx or a.n, a.ny or a.n, a.nz or a.n
    r = a.radius
    d = 2.0 * r
    m = 2.0 * r if a.margin is None else a.margin

    def pid(i, j, k):
        return (k * ny + j) * nx + i

    parts = []
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                parts.append((r + i * d, r + j * d, r + k * d, r, pid(i, j, k), 0))
    bonds = []
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                p = pid(i, j, k)
                if i + 1 < nx:
                    bonds.append((p, pid(i + 1, j, k)))
                if j + 1 < ny:
                    bonds.append((p, pid(i, j + 1, k)))
                if k + 1 < nz:
                    bonds.append((p, pid(i, j, k + 1)))

    if a.drop_bonds > 0.0:
        import random
        rng = random.Random(a.seed)
        bonds = [b for b in bonds if rng.random() >= a.drop_bonds]

    lo = (-m, -m, -m)
    hi = (nx * d + m, ny * d + m, nz * d + m)
    with open(a.out, "w") as f:
        f.write("LSMGeometry 1.2\n")
        f.write("BoundingBox %s\n" % " ".join(repr(float(v)) for v in lo + hi))
        f.write("PeriodicBoundaries 0 0 0\n")
        f.write("Dimension 3D\n")
        f.write("BeginParticles\nSimple\n%d\n" % len(parts))
        for p in parts:
            f.write("%r %r %r %r %d %d\n" % p)
        f.write("EndParticles\n")
        f.write("BeginConnect\n%d\n" % len(bonds))
        for b in bonds:
            f.write("%d %d %d\n" % (b[0], b[1], a.bond_tag))
        f.write("EndConnect\n")
    print("wrote %s: particles %d bonds %d" % (a.out, len(parts), len(bonds)))


if __name__ == "__main__":
    main()
