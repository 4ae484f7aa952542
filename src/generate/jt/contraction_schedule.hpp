// The Jodrey-Tory contraction schedule: how much the outer (nominal) diameter shrinks after a sweep.
//
// Jodrey & Tory (1985) shrink the outer diameter fast while it is far above the inner one (the smallest
// pair distance) and ever more gently as the two approach, by a factor (1/2)^j with
// j = floor(-log10(phi_nominal - phi_actual)): one halving per decade of the gap. Here the rate C is the
// relative decrease of the nominal packing fraction per sweep while the gap exceeds 0.1:
//
//     phi_out' = phi_out * (1 - C * 2^-j),   j = max(0, floor(-log10(phi_out - phi_in))),
//
// with phi_out = N pi d_out^3 / (6 V) and phi_in = N pi d_in^3 / (6 V). The diameter follows as
// d_out' = d_out * cbrt(1 - C * 2^-j). Since doubles of order one differ by at least ~1e-16 when they
// differ at all, j <= 16 while the gap is open, so each sweep shrinks phi_out by at least C * 2^-16: the
// nominal fraction reaches any positive inner fraction in a bounded number of sweeps.
#pragma once

namespace granpack {

// The JT exponent j for a gap phi_out - phi_in > 0 (0 for gaps above 0.1).
int contraction_exponent(double phi_out, double phi_in);

// The factor (1 - C 2^-j) by which phi_out is multiplied; 0 < C < 1 and phi_out > phi_in required.
double contraction_factor(double phi_out, double phi_in, double contraction);

}  // namespace granpack
