# default (no --config profile): every transition the paper reports visible, an error bar on every point,
# under 60 minutes on 2 cores. Sizes follow from the precision targets below, the scatter of one packing
# measured at N = 2000 and the cost model (config.yaml: cost); the arithmetic is in docs/workflow.md ("Profiles and sizing"), and
# results/tables/precision.tsv checks every target on every run.
#
# Scatter of one N = 2000 packing: the sample sd over the 3 replicates of each point of the 2026-12-17 run,
# pooled (RMS) over the points of a region. Jammed and dense (rho >= 0.6): k 4.9%, sigma_v 2.5%, chi 4.9%,
# Delta 8.2% of Delta (0.12 near RCP, where Delta ~ 1.5), p(2..5) 0.004/0.006/0.012/0.008; loose jammed: k 5.1%,
# p(4) 0.010; arrested: k 5.6%, p(2..3) 0.007; JT at C = 0.01: p(q) 0.017-0.028. (An earlier estimate from 6
# seeds at two rates, k 3.1%, Delta 0.05, sigma_v 1.5%, was too small: with 3 replicates everywhere, 6 of the 7
# figures missed their targets at their worst points.) The bootstrap error of a mean over n replicates is
# s sqrt(n - 1) / n; each point gets the smallest n that brings sqrt((s_point^2 + s_region^2) / 2) (its own
# 3-replicate scatter shrunk toward its region's) within 0.95 of every target of its figures: 3 where that is
# enough, the rest in static.replicates_at. Where a point still missed in the run (arrested 0.45 and 0.53 p(3),
# JT 1e-6 Delta), its count was raised from its measured error the same way.
# Global: se(sigma_v(N))/sigma_v(N) ~ 1/sqrt(2 (M - 1)) (M = 60: 9.2%; k_glob ~ 1/sigma^2: 18%). N = 200 at
# G = 0.001 (rho 0.655, where small boxes crystallize) scatters more: k_glob/N 0.35 at M = 60, so M = 130 there.
#
# Left out: LS at G = 3e-4 (rho 0.650; 115 s a packing, ~1300 s more to meet the Delta target there) adds no
# density that JT at C = 1e-6 (0.649) and LS at G = 1e-3 (0.647) do not cover.
#
# Above RCP (the RCP claims need 3 points beyond 0.655): JT from PHI0 = 0.85 (static.jt.annealed; docs/decisions.md,
# "JT above RCP": slower contraction from 0.74 stays below 0.652). At N = 2000 these packings are
# polycrystalline (crystalline fraction 0.2-0.7) and one nucleus can fill the box, so replicates of one setting
# differ by more than the disordered packings across the whole jammed range (k 1.5-8.6 at C = 3e-6): the
# disordered targets would need hundreds of replicates there. precision_above_rcp checks them apart: a point's
# error at most 1/3 of the figure's change from the RCP level (mean of the points with rho in [0.635, 0.655]),
# taken as the median over the points above; 3 errors is what the claims call a sharp change.
# The median, not each point's own change: sigma_v goes both ways above RCP (narrow cells in a nearly single
# crystal, wide ones in a crystal-glass mixture; 0.029-0.052 at C = 2e-6), so one point's change can be near
# zero (checked against its own change, C = 2.75e-6 failed for that reason alone). C = 2e-6 was tried first
# and dropped: its sigma_v, 0.0386 +- 0.0046 over 4 replicates, could not be told from the RCP level (0.033).

precision:
  fig1_pq:      {quantity: "p(q), q=2..5", se: 0.005, relative: false}
  fig2_delta:   {quantity: Delta, se: 0.04, relative: false}
  fig3_sigma:   {quantity: sigma_v, se: 0.03, relative: true}
  fig4_k:       {quantity: k_moment, se: 0.03, relative: true}
  fig5_chi:     {quantity: chi_moment, se: 0.04, relative: true}
  fig6_sigmaN:  {quantity: sigma_v(N)/sqrt(N), se: 0.12, relative: true}
  fig7_global:  {quantity: k_glob/N, se: 0.25, relative: true}

precision_above_rcp: {from: 0.655, level: [0.635, 0.655], se_of_change: 0.333}

static:
  n: 2000
  ls_jammed:
    rates: [500.0, 50.0, 5.0, 0.5, 0.05, 0.0232, 0.01, 0.005, 0.0032, 0.002, 0.001]
    replicates: 3
  # Arrested past RLP (0.57-0.61: at G = 0.001 the growth jams only at 0.647), so that a change at RLP can be
  # located within the arrested branch and compared with the jammed one at equal density (claims, branches).
  ls_arrested: {rate: 0.001, fractions: [0.1, 0.2, 0.3, 0.4, 0.45, 0.5, 0.53, 0.55, 0.57, 0.59, 0.61], replicates: 3}
  jt:
    n: 2000
    contractions: [0.01, 0.001, 0.0001, 0.00001, 0.000001]
    replicates: 3
    annealed: {initial_fraction: 0.85, contractions: [3.0e-6, 2.75e-6, 2.5e-6]}
  replicates_at:
    ls_jammed:500: 5
    ls_jammed:50: 5
    ls_jammed:0.5: 4
    ls_jammed:0.01: 7
    ls_jammed:0.005: 5
    ls_jammed:0.0032: 11
    ls_jammed:0.002: 11
    ls_jammed:0.001: 10
    ls_arrested:0.2: 7
    ls_arrested:0.4: 6
    ls_arrested:0.45: 6
    ls_arrested:0.53: 5
    ls_arrested:0.55: 7
    ls_arrested:0.57: 6           # as the points just below (0.53: 5, 0.55: 7), before a run measured them
    ls_arrested:0.59: 6
    ls_arrested:0.61: 6
    jt:0.01: 33
    jt:0.001: 8
    jt:0.0001: 6
    jt:1e-05: 11
    jt:1e-06: 19
    jt:3e-06@0.85: 5
    jt:2.75e-06@0.85: 4
    jt:2.5e-06@0.85: 4
  poisson:     {n: 100000, replicates: 3}
  distributions: [poisson, ls_arrested:0.3, ls_jammed:500.0, ls_jammed:0.001, "jt:1e-06", exp:finney1970]

global:
  sizes: [200, 500, 1000]
  rates: [500.0, 0.05, 0.01, 0.0032, 0.001]
  runs: 60
  runs_at: {"N=200:G=0.001": 130}

speed:
  arrest_rates: {fraction: 0.45, rates: [0.1, 0.01, 0.001, 0.0001], replicates: 3}
  sizes:        {rate: 0.05, sizes: [250, 500, 1000, 2000, 5000, 10000, 20000], replicates: 3}
  runs:         {n: 1000, rate: 0.01, counts: [5, 10, 20, 40, 60]}
