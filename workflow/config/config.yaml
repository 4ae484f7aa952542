# The workflow's configuration: what every profile shares. A profile (workflow/config/profiles/NAME.yaml,
# chosen with --config profile=NAME, default "default") overrides the sizes, run counts and precision
# targets; command-line --config values override both. Checked against workflow/schemas/config.schema.yaml.
# Units: lengths in sphere diameters d, volumes in d^3; growth rates G in the Skoge et al. (2006) units
# (radius growth per unit time in box sides, <v^2> = 1); JT contraction C per step (docs/cli.md).

profile: default

# Every packing's seed is derived from this one and the packing's identity (kind, N, rate, replicate):
# seed = first 63 bits of sha256("<seed>/<kind>/<identity>"), so a packing is the same file whichever
# figure or profile asks for it, and no two packings share initial conditions.
seed: 2008

granpack: build/bin/granpack

# The smallest Voronoi cell of an equal-sphere packing: the regular dodecahedron around the grain (d^3).
vmin: 0.69378637856443959     # = 10 sqrt(130 - 58 sqrt 5) (d/2)^3, as granpack voronoi uses it

# Bootstrap over replicates (resampling packings, not cells): standard errors and transition intervals.
# Python's random.Random (Mersenne Twister, a fixed algorithm) seeded per statistic: same numbers everywhere.
bootstrap:
  resamples: 1000
  seed: 1

cna:
  cutoff: 1.255                   # d; the paper's threshold (Hales' "near" distance)
  sweep: [1.05, 1.1, 1.15, 1.2, 1.255, 1.3, 1.35, 1.4]   # the paper: features hold from 1.05 to 1.4

voronoi:
  margin: 2.0                     # d; bounded samples: grains closer than this to the hull get no cell
  volumes_dataset: volumes        # the per-grain volumes (d^3) in the file of granpack voronoi --out

# The paper's reference lines (fig2 and the transition claims).
lines:
  rlp: 0.555
  rcp: 0.645

# Experimental samples. Each is imported with its own geometry, checked against its sha256 first (and
# against a SHA256SUMS file beside it, when given). A missing file is reported in the log and in every
# figure table ("missing" rows), never replaced. sha256: null means "not known yet": the file is then
# refused if present (fill in its checksum to use it).
experiments:
  - name: finney1970
    label: Finney (1970)
    path: data/experiments/finney1970/centres.txt
    sha256: 14f550dbc6636544ce883745aecff1ca1bfc42edbb13931c24fb0e3f84e0fe8e
    sums: data/experiments/finney1970/SHA256SUMS
    boundary: bounded
    diameter: 2                   # file units: radius 1
    columns: index,x,y,z
  # The paper's six tomographic samples of acrylic beads (AAS database); not public here.
  - {name: anu_a, label: ANU sample A, path: data/experiments/anu/A.txt, sha256: null, boundary: bounded, diameter: 1, columns: "x,y,z"}
  - {name: anu_b, label: ANU sample B, path: data/experiments/anu/B.txt, sha256: null, boundary: bounded, diameter: 1, columns: "x,y,z"}
  - {name: anu_c, label: ANU sample C, path: data/experiments/anu/C.txt, sha256: null, boundary: bounded, diameter: 1, columns: "x,y,z"}
  - {name: anu_d, label: ANU sample D, path: data/experiments/anu/D.txt, sha256: null, boundary: bounded, diameter: 1, columns: "x,y,z"}
  - {name: anu_e, label: ANU sample E, path: data/experiments/anu/E.txt, sha256: null, boundary: bounded, diameter: 1, columns: "x,y,z"}
  - {name: anu_f, label: ANU sample F, path: data/experiments/anu/F.txt, sha256: null, boundary: bounded, diameter: 1, columns: "x,y,z"}

# Where each method fails, run as workflow jobs (the stability table and figure).
stability:
  fcc:                            # FCC lattice, 4 * cells^3 grains, jittered uniformly by +-eps (d) per coordinate
    cells: 10
    jitters: [0.0, 1.0e-15, 1.0e-14, 1.0e-13, 1.0e-12, 1.0e-11, 1.0e-10, 1.0e-9, 1.0e-8, 1.0e-7, 1.0e-6]
    # A cell is wrong when |V - d^3/sqrt 2| / (d^3/sqrt 2) exceeds base + per_jitter * eps: a jitter eps moves
    # each of the 12 faces (area 0.35 d^2) by at most ~eps, changing an honest cell by < 12 * 0.35 / 0.707 ~ 6 eps;
    # 100 eps leaves room for that, and base = 1e-9 is the accuracy the engine promises on exact lattices;
    # voro++'s command line prints volumes to 6 significant digits (relative resolution 1e-6): its base.
    tolerance: {base: 1.0e-9, voropp_printed: 1.0e-6, per_jitter: 100}
    seed: 7
  ls_pressure:                    # LS stopped at increasing reduced pressure: density, gaps, overlaps
    n: 200
    rate: 0.05
    pressures: [1.0e+3, 1.0e+6, 1.0e+9, 1.0e+12, 1.0e+14, 1.0e+16]
  jt_contraction:                 # JT at contraction rates from slow to far too fast
    n: 500
    contractions: [1.0e-4, 1.0e-3, 1.0e-2, 0.1, 0.5, 0.9]

# The cost model: CPU seconds and peak memory of one job, fitted by make bench (section cost) into the
# table named here (provenance inside; workflow/scripts/cost_model.py reads it). It sizes the profiles
# (snakemake cost_estimate --config profile=NAME; docs/cluster.md) and gives every SLURM job its limits:
# time = time_margin x estimate + job_overhead_s, at least 1 minute; memory = memory_margin x the command's
# fitted peak + job_overhead_mb. The overheads are snakemake's own start inside the job (measured: 1.5 s CPU,
# 10 s wall at load 18 on 2 cores, 80 MB resident).
cost:
  model: workflow/config/cost_model.yaml
  time_margin: 3
  memory_margin: 2
  job_overhead_s: 30
  job_overhead_mb: 100
