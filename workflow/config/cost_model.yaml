# The cost model the workflow reads (workflow/scripts/cost_model.py): written by make bench
# (tests/bench/fit_cost.py from results/timing/bench/cost.tsv); refit it, do not edit it.
provenance: {source: 'make bench, section cost (tests/bench/bench_cost.sh), fitted by tests/bench/fit_cost.py',
  commit: 0cdc550, host_cpu: AMD EPYC, cores: 2, calibration_loop: '5.01877e+07', load_average_range: 13.79-16.98,
  main_n: 1000, rows: 32, cpu: 'user + system seconds of the whole command (GNU time), one seed per setting'}
cpu:
  ls_jammed:
    rates: [0.0003, 0.001, 0.0032, 0.01, 0.05, 0.5, 500.0]
    seconds_per_grain: [0.0401, 0.0133, 0.00417, 0.00152, 0.0005, 0.00029, 0.0003]
  ls_arrested:
    rate: 0.001
    fractions: [0.1, 0.3, 0.45, 0.55]
    seconds_per_grain: [0.00037, 0.00097, 0.00188, 0.00308]
  jt:
    contractions: [1.0e-06, 1.0e-05, 0.0001, 0.001, 0.01]
    seconds_per_grain: [0.00555, 0.0009, 0.00014, 6.0e-05, 4.0e-05]
  jt_annealed:
    initial_fraction: 0.85
    contractions: [2.5e-06, 5.0e-06, 1.0e-05]
    seconds_per_grain: [0.0157, 0.00668, 0.00406]
  poisson: {startup_s: 0.0222, seconds_per_grain: 7.78e-07}
  voronoi: {startup_s: 0.00735, seconds_per_grain: 1.39e-05}
  cna: {startup_s: 0.0228, seconds_per_grain: 2.22e-06}
memory_kb:
  ls: {base: 15130, per_grain: 0.209}
  jt: {base: 15138, per_grain: 0.118}
  poisson: {base: 14688, per_grain: 0.046}
  voronoi: {base: 17644, per_grain: 0.974}
  cna: {base: 15553, per_grain: 0.169}
