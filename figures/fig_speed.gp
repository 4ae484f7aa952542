# Speed against accuracy, one panel per quantity: CPU time spent on one plotted point against the relative
# error it leaves ((bootstrap standard error over replicates + |bias against the slowest rate / largest N /
# all runs|) / |reference value|), one curve per knob, labelled at its costly end; the Pareto front (the
# cheapest way this run found to each error) in grey behind; each profile's operating point, where this run
# measured its setting, in its own symbol, named in the key above. Table: results/timing/fig_speed.tsv (this run's own timings,
# outside the manifest); the front is computed here, from the measured rows.
width = 6.3; height = 2.8
load "figures/style.gp"

# The table into arrays (it has a few dozen rows): kind, choice, setting, CPU time, error.
n = 0
stats table using (n = n + 1, 0) nooutput
array K[n]; array C[n]; array G[n]; array X[n]; array Y[n]
i = 0
stats table using (i = i + 1, K[i] = strcol("kind"), C[i] = strcol("choice"), G[i] = strcol("setting"), \
  X[i] = (strcol("status") eq "ok" ? column("cpu_seconds") : NaN), \
  Y[i] = (strcol("status") eq "ok" ? column("rel_error") : NaN), 0) nooutput
isop(s) = s[1:16] eq "operating point:"
opname(s) = s[18:]
ok(j) = X[j] == X[j] && Y[j] == Y[j] && X[j] > 0 && Y[j] > 0

# Panels and their knobs (the "n" rows repeat "estimator_moment": same packings, same moment k).
array title_of[3] = ["(a) k, arrested LS; knob G", "(b) k, jammed LS; knob N", "(c) {/Symbol s}_v(N) / N^{1/2}; knob M"]
array knobs_of[3] = ["growth_rate", "estimator_moment estimator_mle", "runs"]
knob_name(c) = c eq "growth_rate" ? "G" : c eq "runs" ? "M" : "N"
knob_note(c) = c eq "estimator_moment" ? "moment k" : c eq "estimator_mle" ? "ML k" : ""
in_panel(p, c) = strstrt(" ".knobs_of[p]." ", " ".c." ") > 0
knob_colour(c) = c eq "growth_rate" ? family[1] : c eq "estimator_moment" ? family[2] : c eq "estimator_mle" ? family[3] : family[5]
knob_pt(c) = c eq "growth_rate" ? 1 : c eq "estimator_moment" ? 2 : c eq "estimator_mle" ? 4 : 8

# One shared range, so that the panels compare: every measured point, with room on the right for the labels.
xlo = 1e300; xhi = 0; ylo = 1e300; yhi = 0
do for [j = 1:n] { if (ok(j)) { xlo = (X[j] < xlo ? X[j] : xlo); xhi = (X[j] > xhi ? X[j] : xhi); ylo = (Y[j] < ylo ? Y[j] : ylo); yhi = (Y[j] > yhi ? Y[j] : yhi) } }
if (xhi == 0) { xlo = 0.1; xhi = 1; ylo = 0.01; yhi = 1 }
set logscale xy
xmin_ = xlo / 5; xmax_ = xhi * 30
set xrange [xmin_ : xmax_]
set yrange [ylo / 2.5 : yhi * 2.5]
set format x "10^{%T}"
set format y "10^{%T}"
unset mxtics; unset mytics
set xlabel "CPU time per point  (s)"
set ylabel "relative error left  (1)"

# The Pareto front of a panel: its measured points by increasing CPU time, each kept when its error is below
# every cheaper one's; drawn as steps (the error stays until the next cheapest improvement is paid for).
# (Plotted as an array: `set datafile columnheaders` takes its first element for a header, hence one spare.)
array FX[n + 1]; array FY[n + 1]
front(p) = sprintf("m = 0; do for [j = 1:n] { if (K[j] eq 'measured' && in_panel(%d, C[j]) && C[j] ne 'n' && ok(j)) { m = m + 1; FX[m] = X[j]; FY[m] = Y[j] } }; do for [a = 1:m] { do for [b = a + 1:m] { if (FX[b] < FX[a] || (FX[b] == FX[a] && FY[b] < FY[a])) { t = FX[a]; FX[a] = FX[b]; FX[b] = t; t = FY[a]; FY[a] = FY[b]; FY[b] = t } } }; nf = 0; best = 1e300; do for [a = 1:m] { if (FY[a] < best) { nf = nf + 1; FX[nf] = FX[a]; FY[nf] = FY[a]; best = FY[a] } }", p)

# Operating points: one symbol per profile, named in the key above the panels (a name beside its point
# would land on a curve wherever the point sits off it); the front's entry explains the grey steps.
array profiles[3] = ["smoke", "default", "paper"]
array profile_pt[3] = [13, 5, 9]
set key at screen 0.5, screen 0.995 center top horizontal maxrows 2 reverse Left samplen 1.5 width 0.5 font ",8"
set multiplot layout 1, 3 margins 0.09, 0.99, 0.16, 0.80 spacing 0.045, 0
do for [p = 1:3] {
  set title title_of[p] font ",9"
  if (p > 1) { set format y ""; unset ylabel }
  unset label
  eval front(p)
  # Each knob's curve named at its costly end: the range of the knob it spans, or the estimator.
  do for [c in knobs_of[p]] {
    first = 0; last = 0
    do for [j = 1:n] { if (K[j] eq "measured" && C[j] eq c && ok(j)) { if (first == 0 || X[j] < X[first]) { first = j }; if (last == 0 || X[j] > X[last]) { last = j } } }
    if (last > 0) {
      txt = (knob_note(c) ne "" ? knob_note(c) : sprintf("%s %s{/Symbol \256}%s", knob_name(c), G[first], G[last]))
      # Right of the point if it fits in the panel (about 0.06 in a character at 8 pt, the panel 1.7 in wide),
      # else left of it, below the curve that rises to the left.
      room = (log(xmax_) - log(X[last])) / (log(xmax_) - log(xmin_)) * 1.7
      glyphs = (knob_note(c) ne "" ? strlen(txt) : strlen(sprintf("%s %s>%s", knob_name(c), G[first], G[last])))
      if (room > 0.06 * glyphs + 0.15) {
        set label txt at X[last], Y[last] offset 1.4, 0 left font ",8" tc rgb knob_colour(c)
      } else {
        set label txt at X[last], Y[last] offset -1.4, -0.3 right font ",8" tc rgb knob_colour(c)
      }
    }
  }
  eval strip
  if (p > 1) { unset key }
  plot FX using (column(1) - 1 <= nf ? FX[int(column(1)) - 1] : NaN):(column(1) - 1 <= nf ? FY[int(column(1)) - 1] : NaN) with steps lc rgb "#C8C8C8" lw 6 \
         title (p == 1 ? "Pareto front" : ""), \
       for [c in knobs_of[p]] table using ((strcol("kind") eq "measured" && strcol("choice") eq c && strcol("status") eq "ok") ? column("cpu_seconds") : NaN):"rel_error" \
         with linespoints lc rgb knob_colour(c) pt knob_pt(c) ps 0.5 lw 1.2 notitle, \
       for [q = 1:3] table using ((strcol("kind") eq "operating point: ".profiles[q] && in_panel(p, strcol("choice")) && strcol("choice") ne "n" && strcol("status") eq "ok") ? column("cpu_seconds") : NaN):"rel_error" \
         with points lc rgb "#000000" pt profile_pt[q] ps 0.8 notitle, \
       for [q = 1:3] NaN with points lc rgb "#000000" pt profile_pt[q] ps 0.8 title (p == 1 ? profiles[q]." (operating point)" : "")
}
unset multiplot
