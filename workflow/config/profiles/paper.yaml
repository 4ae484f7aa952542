# paper: the paper's scale, for a cluster (workflow/profiles/slurm). N = 10^4 static samples at 15 LS
# growth rates from 500 to 1e-5, arrested packings 0.1..0.55 at rate 1e-3, 25 JT packings of 10^4, global
# fluctuations at N = 200..10^4 with 200 runs per point. `snakemake -n --config profile=paper` counts the
# jobs; docs/workflow.md gives the CPU time estimated from the benchmarks.

precision:
  fig1_pq:      {quantity: "p(q), q=2..5", se: 0.005, relative: false}
  fig2_delta:   {quantity: Delta, se: 0.02, relative: false}
  fig3_sigma:   {quantity: sigma_v, se: 0.02, relative: true}
  fig4_k:       {quantity: k_moment, se: 0.02, relative: true}
  fig5_chi:     {quantity: chi_moment, se: 0.02, relative: true}
  fig6_sigmaN:  {quantity: sigma_v(N)/sqrt(N), se: 0.05, relative: true}
  fig7_global:  {quantity: k_glob/N, se: 0.1, relative: true}

# Polycrystalline points (rho above the RCP claims' interval) checked apart: as in the default profile.
precision_above_rcp: {from: 0.655, level: [0.635, 0.655], se_of_change: 0.333}

static:
  n: 10000
  ls_jammed:
    rates: [500.0, 50.0, 5.0, 0.5, 0.05, 0.0232, 0.01, 0.005, 0.0032, 0.002, 0.001, 0.0003, 0.0001, 0.00003, 0.00001]
    replicates: 3
  ls_arrested: {rate: 0.001, fractions: [0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.53, 0.55], replicates: 3}
  jt:
    n: 10000
    contractions: [0.01, 0.001, 0.0001, 0.00003, 0.00001]
    replicates: 5
    # Above RCP (docs/decisions.md, "JT above RCP"): at N = 10^4 the pack crystallizes more slowly than at 2000
    # (PHI0 0.85: C = 1e-5 -> 0.651, 3e-6 -> 0.657 in 219 s, one seed each); slower settings by extrapolation.
    annealed: {initial_fraction: 0.85, contractions: [3.0e-6, 2.0e-6, 1.0e-6]}
  poisson:     {n: 100000, replicates: 10}
  distributions: [poisson, ls_arrested:0.3, ls_jammed:500.0, ls_jammed:0.0032, jt:0.00001, exp:finney1970]

global:
  sizes: [200, 500, 1000, 2000, 5000, 10000]
  rates: [500.0, 0.5, 0.05, 0.0232, 0.01, 0.005, 0.0032, 0.002]
  runs: 200

speed:
  arrest_rates: {fraction: 0.45, rates: [0.1, 0.01, 0.001, 0.0001], replicates: 3}
  sizes:        {rate: 0.05, sizes: [500, 1000, 2000, 5000, 10000, 20000], replicates: 3}
  runs:         {n: 1000, rate: 0.05, counts: [10, 20, 50, 100, 200]}

stability:
  fcc: {cells: 10}
