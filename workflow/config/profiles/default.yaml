# default (no --config profile): every transition the paper reports visible, an error bar on every point,
# under 60 minutes on 2 cores. The sizes follow from the precision targets below and the measured scatter
# and cost (README, "Sizing": the arithmetic, and results/tables/precision.tsv checks each target).

precision:
  fig1_pq:      {quantity: "p(q), q=2..5", se: 0.01, relative: false}
  fig2_delta:   {quantity: Delta, se: 0.05, relative: true}
  fig3_sigma:   {quantity: sigma_v, se: 0.03, relative: true}
  fig4_k:       {quantity: k_moment, se: 0.03, relative: true}
  fig5_chi:     {quantity: chi_moment, se: 0.03, relative: true}
  fig6_sigmaN:  {quantity: sigma_v(N)/sqrt(N), se: 0.12, relative: true}
  fig7_global:  {quantity: k_glob/N, se: 0.25, relative: true}

static:
  n: 2000
  ls_jammed:   {rates: [500.0, 50.0, 5.0, 0.5, 0.05, 0.0232, 0.01, 0.005, 0.0032, 0.002], replicates: 3}
  ls_arrested: {rate: 0.001, fractions: [0.1, 0.2, 0.3, 0.4, 0.45, 0.5, 0.53, 0.55], replicates: 3}
  jt:          {n: 2000, contractions: [0.01, 0.001, 0.0001, 0.00001], replicates: 3}
  poisson:     {n: 100000, replicates: 3}
  distributions: [poisson, ls_arrested:0.3, ls_jammed:500.0, ls_jammed:0.0032, jt:0.00001, exp:finney1970]

global:
  sizes: [200, 500, 1000]
  rates: [500.0, 0.05, 0.01, 0.0032]
  runs: 40

speed:
  arrest_rates: {fraction: 0.45, rates: [0.1, 0.01, 0.001], replicates: 3}
  sizes:        {rate: 0.05, sizes: [250, 500, 1000, 2000, 10000], replicates: 3}
  runs:         {n: 500, rate: 0.05, counts: [5, 10, 20, 40]}
