# The claims table's rules, frozen in one file: every threshold, window and planted alternative that
# workflow/scripts/paper_claims.py and paper_calibration.py use. The paper quotes each value through the claims
# macros (\gpm{rules/...}), so text and rules cannot drift apart. Checked by workflow/schemas/claims.schema.yaml.
# A change here is a change of rule: docs/claims.md and the paper's methods list when and why each one changed.

# Where the original places each transition, to the precision it quotes it.
intervals:
  rlp: [0.545, 0.565]          # "rho ~ 0.555"
  rlp_pq: [0.55, 0.56]         # p(2), p(4): "between rho = 0.55 and 0.56"
  rcp: [0.635, 0.655]          # "rho ~ 0.645"
  kauzmann: [0.65, 0.67]       # "rho_K ~ 0.66"

# The points a breakpoint fit near each transition sees.
windows:
  rlp: [0.40, 0.62]
  rcp: [0.58, 0.75]

fit:
  min_side: 3                  # points on each side of a breakpoint, at least (within one branch)
  reach: 5                     # ... and at most (the nearest ones to the gap)
  sharp_z: 3.0                 # a change is sharp when its jump or slope change is this many errors from zero,
                               # and the two lines beat one quadratic through the same points by as much
  partly_z: 2.0                # a break inside the interval is "partly" only with a change of this many errors
  draws: 2000                  # Monte Carlo redraws for a breakpoint's 95% interval
  seed: 20080101
  # A mean over n replicates has a Student t error with n - 1 degrees of freedom: its error bar is widened
  # to the normal one of equal 95% coverage, t(0.975, n - 1) / 1.96 times the usual s / sqrt(n).
  student_t: true

# The series fitted apart (each on its own): LS arrested, LS jammed, JT disordered and JT crystallised.
branches:
  names: [ls_arrested, ls_jammed, jt_disordered, jt_crystallised]
  # A JT point is crystallised when the mean crystalline fraction of its packings (grains with 12 neighbours
  # within 1.255 d, each pair sharing 4: FCC/HCP-like) is above this; granpack cna reports it for every packing.
  crystalline_threshold: 0.1
  # Two branches differ at equal density where at least this many points of one lie this many combined errors
  # (fit.sharp_z) from the other's curve interpolated at their rho: the evidence for "partly (between protocols)".
  between_min_points: 2
  # Which branches are compared at equal density, per claimed interval: at RLP the arrested packings past 0.555
  # against the jammed ones (the protocols the original's RLP separates); at RCP no two disordered branches meet
  # across the interval (their difference elsewhere says nothing about RCP), so only the pooled fit counts.
  equal_density:
    rlp: [[ls_arrested, ls_jammed]]
    rlp_pq: [[ls_arrested, ls_jammed]]

values:
  poisson_k: 5.586             # Gilbert (1962), the original's value at rho = 0
  poisson_rel_tol: 0.01        # ... partly within 1% when |z| > z_near
  z_agree: 2.0                 # a value agrees with a claimed one within this many standard errors
  z_near: 4.0                  # ... and is close (partly) within this many
  linear_r2: 0.97              # "about linearly": weighted R^2 of a line at least this
  jammed_k: [11.0, 15.0]       # "between 11 and 15 when jammed"
  k_range: [9.0, 25.0]         # "9 <= k <= 25" (k-gamma fits of refs. AsteEPL07, AsteKGammaPRE08)
  ks_max: 0.02                 # a k-gamma fit is good when its Kolmogorov-Smirnov distance is at most this
  collapse_p: 0.01             # sigma_v(N)/sqrt(N) is consistent with one value at a rate when the chi^2 test
                               # across N gives p >= this (enough for "partly": consistency is not collapse)
  collapse_drift: 0.05         # ... and collapses ("reproduced") when the 90% interval of the exponent a of a
                               # drift N^a lies inside +-this (equivalence: two one-sided 5% tests); N^0.05 is a
                               # 22% change over N = 200..10^4, what the original's figure would show
  share_reproduced: 0.8        # share of points (rates, cutoffs, samples) that must pass for "reproduced"
  share_partly: 0.5            # ... for "partly"
  dense_from: 0.60             # the dense branch whose compactivity is extrapolated to zero
  experiment_z: 3.0            # an experiment lies on the simulated curve within this many combined errors
  fcc: 0.7405                  # pi/sqrt(18): no packing of equal spheres is denser
  ls_range: [0.56, 0.65]       # "jammed configurations with packing fractions between 0.56 and 0.65"
  range_tol: 0.005             # ... each end reproduced within this

# What each transition claim tests and the change the original shows there (the planted alternative of the
# calibration). The reference text carries no figure images, so the sizes come from its words, fixed here before
# any default-profile run was read: k "drastically decreases" on jamming to 11-15 from its almost linear rise
# (a fall of a fifth: 0.2 of k), which through k = (Vbar - Vmin)^2 / sigma_v^2 at continuous Vbar is a rise of
# 0.12 of sigma_v and of 0.25 of chi = sigma_v^2 / (Vbar - Vmin); p(q) and Delta "change sharply" with no number:
# 0.05 of p(q) and 0.1 of Delta. Above RCP the quantities that vanish in a crystal (p(3), p(5), Delta, sigma_v,
# chi; k too, in the original's words) head to zero at the crystal's density 0.7405: a kink whose slope change
# takes the level at RCP to zero there. kind: jump (a step of `size` times the level at the claimed location) or
# kink (a slope change of -level / (0.7405 - location), times `size`); sign: the claimed sign of the change
# (0: either), which the verdict checks.
transitions:
  p2_rlp:    {column: p2, interval: rlp_pq, window: rlp, sign: 0, kind: jump, size: 0.05}
  p4_rlp:    {column: p4, interval: rlp_pq, window: rlp, sign: 0, kind: jump, size: 0.05}
  p3_rcp:    {column: p3, interval: rcp, window: rcp, sign: 0, kind: kink, size: 1.0}
  p5_rcp:    {column: p5, interval: rcp, window: rcp, sign: 0, kind: kink, size: 1.0}
  delta_rlp: {column: delta, interval: rlp, window: rlp, sign: 0, kind: jump, size: 0.1}
  delta_rcp: {column: delta, interval: rcp, window: rcp, sign: 0, kind: kink, size: 1.0}
  sigma_rlp: {column: sigma_v, interval: rlp, window: rlp, sign: 0, kind: jump, size: 0.12}
  sigma_rcp: {column: sigma_v, interval: rcp, window: rcp, sign: 0, kind: kink, size: 1.0}
  k_rlp:     {column: k_moment, interval: rlp, window: rlp, sign: -1, kind: jump, size: -0.2}
  k_rcp:     {column: k_moment, interval: rcp, window: rcp, sign: -1, kind: kink, size: 1.0}
  chi_rlp:   {column: chi_moment, interval: rlp, window: rlp, sign: 0, kind: jump, size: 0.25}
  chi_rcp:   {column: chi_moment, interval: rcp, window: rcp, sign: 0, kind: kink, size: 1.0}

# The calibration (paper_calibration.py): every transition rule on the run's own layout and errors.
calibration:
  simulations: 1000            # per null family and per rule (and for the alternative of the original's size)
  scan_simulations: 200        # per step size when searching the smallest step with 80% power
  scan_factors: [0.25, 0.5, 1.0, 2.0, 4.0, 8.0]   # step sizes tried, in units of the original's
  interval_draws: 100          # Monte Carlo draws of a breakpoint's interval inside the loop (the verdict uses it
                               # only to say "partly" for a sharp break just outside the claimed interval)
  seed: 12
  max_false_reproduced: 0.05   # a rule that says "reproduced" more often under a smooth null is capped at "partly"
  min_power: 0.8               # ... and so is one that finds the original's change less often than this
  # The other calibrated rules (paper_calibration_values.py): the claim's negation by a stated margin (nulls:
  # "reproduced" there is false) and the claim holding (alternatives: "reproduced" there is the power), each on
  # the run's own points and errors. Fixed 2026-12-18 from the claims' words, before the default run of these
  # rules was read.
  claims:
    # k of Poisson points: 1% off Gilbert's value (values.poisson_rel_tol) against exactly his value.
    k_poisson: {nulls: {low: 5.53014, high: 5.64186}, alternatives: {exact: 5.586}}
    # Every jammed LS point's k one unit outside [11, 15] against half a unit inside either edge.
    k_jammed_range: {nulls: {below: 10.0, above: 16.0}, alternatives: {low: 11.5, high: 14.5}}
    # sigma_v(N)/sqrt(N) drifting as N^(+-values.collapse_drift) from each rate's own mean, against N^0.
    collapse: {}
    # Global k per grain with no peak (flat at the run's mean, and the run's own weighted line) against a peak
    # at the middle of the RCP interval: a tent on the flat level, `size` times it high, falling to the level at
    # the sampled densities' ends (the original: "a clear peak at the RCP limit").
    kglob_peak: {size: 0.2}
    # ln(chi_N / chi) on the run's own slope crossing zero two RCP-interval widths below or above the interval
    # (the rule says "partly" within one) against crossing at its middle. Added after the default run of these
    # rules was read: a calibration of the unchanged rule, not a change of it.
    chi_coincide_rcp: {offset_widths: 2}
