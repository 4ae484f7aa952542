"""An FCC lattice of unit-diameter spheres (nearest neighbours at d = 1, cubic cell a = sqrt 2,
4 cells^3 grains in a periodic cube of side cells * a), every coordinate jittered by a uniform amount in
[-eps, eps] from a seeded random.Random. The exact Voronoi cell of every grain of the unjittered lattice is
the rhombic dodecahedron of volume d^3/sqrt 2. The lattice is shifted by a/4 so that no jittered point
leaves [0, L). Writes 'index x y z' lines at 17 significant digits (the stability table's input for both
granpack and voro++). Run by the fcc_lattice rule."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import wf  # noqa: E402


def lattice(cells, eps, rng):
    a = math.sqrt(2.0)
    basis = [(0, 0, 0), (0.5, 0.5, 0), (0.5, 0, 0.5), (0, 0.5, 0.5)]
    pts = []
    for i in range(cells):
        for j in range(cells):
            for k in range(cells):
                for b in basis:
                    pts.append(tuple((c + bc + 0.25) * a + (rng.uniform(-eps, eps) if eps > 0 else 0.0)
                                     for c, bc in zip((i, j, k), b)))
    return pts, cells * a


def main(sm):
    cells, eps = int(sm.params.cells), float(sm.params.eps)
    rng = wf.rng_for(sm.params.seed, f"fcc/{cells}/{sm.wildcards.eps}")
    pts, side = lattice(cells, eps, rng)
    lines = [f"# FCC lattice, {len(pts)} grains, periodic cube side {side!r} d, jitter +-{eps!r} d"]
    lines += [f"{i + 1} {x:.17g} {y:.17g} {z:.17g}" for i, (x, y, z) in enumerate(pts)]
    wf.write_text(sm.output.txt, "\n".join(lines) + "\n")
    wf.write_text(sm.output.side, f"{side:.17g}\n")
    wf.seal(sm.output.sums, [sm.output.txt, sm.output.side])


if __name__ == "__main__":
    main(wf.snakemake_args())
