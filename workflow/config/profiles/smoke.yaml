# smoke: every figure at tiny sizes, in under 5 minutes on 2 cores once granpack is built (CI runs it end to
# end and compares its hashes with workflow/reference/MANIFEST.smoke.sha256). Its numbers are not physics:
# error bars are wide and finite-size effects large; it proves the pipeline, not the paper.

precision:                        # deliberately loose: 2-3 replicates per point
  fig1_pq:      {quantity: "p(q), q=2..5", se: 0.05, relative: false}
  fig2_delta:   {quantity: Delta, se: 0.2, relative: false}
  fig3_sigma:   {quantity: sigma_v, se: 0.3, relative: true}
  fig4_k:       {quantity: k_moment, se: 0.3, relative: true}
  fig5_chi:     {quantity: chi_moment, se: 0.3, relative: true}
  fig6_sigmaN:  {quantity: sigma_v(N)/sqrt(N), se: 0.5, relative: true}
  fig7_global:  {quantity: k_glob/N, se: 3.0, relative: true}

static:
  n: 250
  ls_jammed:   {rates: [500.0, 0.5, 0.05, 0.01], replicates: 2}
  ls_arrested: {rate: 0.01, fractions: [0.1, 0.3, 0.45, 0.55, 0.58], replicates: 2}   # 0.58: past RLP
  jt:          {n: 250, contractions: [0.01, 0.001], replicates: 2}
  poisson:     {n: 5000, replicates: 2}
  distributions: [poisson, ls_arrested:0.3, ls_jammed:500, ls_jammed:0.01, jt:0.001, exp:finney1970]

global:
  sizes: [100, 250]
  rates: [500.0, 0.05]
  runs: 8

speed:
  arrest_rates: {fraction: 0.45, rates: [0.1, 0.01], replicates: 2}
  sizes:        {rate: 0.05, sizes: [100, 250], replicates: 2}
  runs:         {n: 250, rate: 0.05, counts: [2, 4, 8]}

stability:
  fcc: {cells: 6}
  ls_pressure: {n: 64, pressures: [1.0e+3, 1.0e+6, 1.0e+9, 1.0e+12, 1.0e+14]}
  jt_contraction: {n: 128, contractions: [1.0e-3, 1.0e-2, 0.1, 0.9]}
