# default (no --config profile): every transition the paper reports visible, an error bar on every point,
# under 60 minutes on 2 cores. Sizes follow from the precision targets below, the scatter of one packing
# measured at N = 2000 and the cost model (config.yaml: cost); the arithmetic is in README ("Sizing"), and
# results/tables/precision.tsv checks every target on every run.
#
# Scatter of one N = 2000 jammed packing (6 seeds each at G = 0.05 and 0.0032): k 3.1%, Delta 0.05 (abs),
# sigma_v 1.5%, p(q) 0.004 (abs). Standard error of a point = scatter / sqrt(replicates): 3 replicates give
# k 1.8%, Delta 0.03, sigma_v 0.9%, p(q) 0.0023; all inside the targets. Global: se(sigma_v(N))/sigma_v(N)
# ~ 1/sqrt(2 (M - 1)): M = 60 runs give 9.2% (k_glob, ~ 1/sigma^2: 18%).

precision:
  fig1_pq:      {quantity: "p(q), q=2..5", se: 0.005, relative: false}
  fig2_delta:   {quantity: Delta, se: 0.04, relative: false}
  fig3_sigma:   {quantity: sigma_v, se: 0.03, relative: true}
  fig4_k:       {quantity: k_moment, se: 0.03, relative: true}
  fig5_chi:     {quantity: chi_moment, se: 0.04, relative: true}
  fig6_sigmaN:  {quantity: sigma_v(N)/sqrt(N), se: 0.12, relative: true}
  fig7_global:  {quantity: k_glob/N, se: 0.25, relative: true}

static:
  n: 2000
  ls_jammed:
    rates: [500.0, 50.0, 5.0, 0.5, 0.05, 0.0232, 0.01, 0.005, 0.0032, 0.002, 0.001, 0.0003]
    replicates: 3
  ls_arrested: {rate: 0.001, fractions: [0.1, 0.2, 0.3, 0.4, 0.45, 0.5, 0.53, 0.55], replicates: 3}
  jt:          {n: 2000, contractions: [0.01, 0.001, 0.0001, 0.00001, 0.000001], replicates: 3}
  poisson:     {n: 100000, replicates: 3}
  distributions: [poisson, ls_arrested:0.3, ls_jammed:500.0, ls_jammed:0.0003, "jt:1e-06", exp:finney1970]

global:
  sizes: [200, 500, 1000]
  rates: [500.0, 0.05, 0.01, 0.0032, 0.001]
  runs: 60

speed:
  arrest_rates: {fraction: 0.45, rates: [0.1, 0.01, 0.001, 0.0001], replicates: 3}
  sizes:        {rate: 0.05, sizes: [250, 500, 1000, 2000, 5000, 10000, 20000], replicates: 3}
  runs:         {n: 1000, rate: 0.01, counts: [5, 10, 20, 40, 60]}
