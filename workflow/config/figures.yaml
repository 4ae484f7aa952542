# The figure registry: the one place that says what makes each figure. Rules, scripts, the schema check and
# the paper read it (workflow/rules/config.smk loads it); adding a figure is one entry here plus its gnuplot
# script (and, for a new kind of table, its view in the producing rule's script).
#   table        the table the figure is drawn from (figures/<id>.tsv, checksummed; timings live apart)
#   checksummed  false for a table of timings (outside the manifest); default true
#   rule         the workflow rule that writes the table
#   view         how that rule's script makes the table (points: a view of results/tables/points.tsv)
#   title        the table's title line (points, cutoffs and global views)
#   columns      the plotted columns (points view: the statistics, each with its _se)
#   skip         series left out of the table and of the precision check
#   plot_vars    the gnuplot variables beyond the table and the reference lines (plot.smk: plot_vars)
#   inputs       what the figure is made from, for the paper's provenance: groups of packings (targets.smk:
#                packing_set) and the analyses run on them; experiments: which samples' labels it shows
#   precision    the figure's precision check: the table it reads and its (value, standard error) columns;
#                every profile sets a target (precision: in workflow/config/profiles/*.yaml) for each of these
#   bins, xmax   the histogram of the volumes view
#   claims       the option under which the claims script reads this table (paper.smk: paper_claims)
fig1_pq:
  table: figures/fig1_pq.tsv
  rule: aggregate_static
  script: figures/fig1_pq.gp
  view: points
  title: "Fig. 1: fractions p(q) of neighbour pairs with q common neighbours against rho"
  columns: [rho, p2, p3, p4, p5]
  skip: [poisson]
  inputs: {groups: [{packings: with_cna, analyses: [voronoi, cna]}], experiments: present}
  precision: {table: points, measures: [[p2, p2_se], [p3, p3_se], [p4, p4_se], [p5, p5_se]]}
fig2_delta:
  table: figures/fig2_delta.tsv
  rule: aggregate_static
  script: figures/fig2_delta.gp
  view: points
  title: "Fig. 2: Delta = p(3)p(5)/(p(2)p(4)) against rho"
  columns: [rho, delta]
  skip: [poisson]
  inputs: {groups: [{packings: with_cna, analyses: [voronoi, cna]}], experiments: present}
  precision: {table: points, measures: [[delta, delta_se]]}
fig3_sigma:
  table: figures/fig3_sigma.tsv
  rule: aggregate_static
  script: figures/fig3_sigma.gp
  view: points
  title: "Fig. 3: standard deviation of the Voronoi volumes against rho"
  columns: [rho, sigma_v]
  skip: [poisson]
  inputs: {groups: [{packings: with_cna, analyses: [voronoi]}], experiments: present}
  precision: {table: points, measures: [[sigma_v, sigma_v_se]]}
fig4_k:
  table: figures/fig4_k.tsv
  rule: aggregate_static
  script: figures/fig4_k.gp
  view: points
  title: "Fig. 4: k against rho (Poisson points at rho = 0)"
  columns: [rho, k_moment, k_mle]
  skip: []
  inputs: {groups: [{packings: static, analyses: [voronoi]}], experiments: present}
  precision: {table: points, measures: [[k_moment, k_moment_se]]}
fig5_chi:
  table: figures/fig5_chi.tsv
  rule: aggregate_static
  script: figures/fig5_chi.gp
  view: points
  title: "Fig. 5: compactivity chi against rho"
  columns: [rho, chi_moment, chi_mle]
  skip: [poisson]
  inputs: {groups: [{packings: with_cna, analyses: [voronoi]}], experiments: present}
  precision: {table: points, measures: [[chi_moment, chi_moment_se]]}
fig6_sigmaN:
  table: figures/fig6_sigmaN.tsv
  rule: aggregate_global
  script: figures/fig6_sigmaN.gp
  view: global_sigma
  title: "Fig. 6: sigma_v(N)/sqrt(N) against rho for each N, and the local sigma_v"
  plot_vars: [sizes]
  inputs: {groups: [{packings: global}, {packings: ls_jammed, analyses: [voronoi]}]}
  precision: {table: global, measures: [[sigma_over_sqrt_n, sigma_over_sqrt_n_se]]}
fig7_global:
  table: figures/fig7_global.tsv
  rule: aggregate_global
  script: figures/fig7_global.gp
  view: global_k
  title: "Fig. 7: global k/N and chi against rho for each N, and the local ones"
  plot_vars: [sizes]
  inputs: {groups: [{packings: global}, {packings: ls_jammed, analyses: [voronoi]}]}
  precision: {table: global, measures: [[k_glob_per_grain, k_glob_per_grain_se]]}
fig_entropy:
  table: figures/fig_entropy.tsv
  rule: aggregate_static
  script: figures/fig_entropy.gp
  view: points
  title: "Entropy per grain S = k[1 + ln((Vbar - Vmin)/(k Lambda^3))] against rho, Lambda = d (its zero is arbitrary: S changes by -k ln(Lambda^3/d^3) with Lambda)"
  columns: [rho, entropy, k_moment]
  skip: [poisson]
  inputs: {groups: [{packings: with_cna, analyses: [voronoi]}], experiments: present}
fig_cutoffs:
  table: figures/fig_cutoffs.tsv
  rule: aggregate_static
  script: figures/fig_cutoffs.gp
  view: cutoffs
  title: "p(q) and Delta at every cutoff of the sweep"
  columns: [rho, p2, p3, p4, p5, delta]
  plot_vars: [cutoffs]
  inputs: {groups: [{packings: with_cna, analyses: [voronoi, cna]}], experiments: present}
  claims: cutoffs
fig_volumes:
  table: figures/fig_volumes.tsv
  rule: aggregate_volumes
  script: figures/fig_volumes.gp
  view: volumes
  bins: 48
  xmax: 4.0
  plot_vars: [panels]
  inputs: {groups: [{packings: distributions, analyses: [voronoi]}], experiments: distributions}
fig_stability:
  table: figures/fig_stability.tsv
  rule: aggregate_stability
  script: figures/fig_stability.gp
  view: stability
  plot_vars: [tolerances]
  inputs: {groups: [{packings: stability}]}
fig_speed:
  table: results/timing/fig_speed.tsv
  checksummed: false
  rule: aggregate_speed
  script: figures/fig_speed.gp
  view: speed
  inputs: {groups: [{packings: speed}, {packings: speed_analysed, analyses: [voronoi]}]}
