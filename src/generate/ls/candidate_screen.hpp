// The screen every LS prediction runs over its candidates before the exact contact test: the candidates
// that certainly cannot touch the particle before their own pending event are dropped without a branch per
// candidate (near jamming the signs it tests are coin flips, and a mispredicted branch cost more than the
// arithmetic), two at a time in SSE2 lanes where the machine has them. The survivors go, in their order, to
// the engine's exact test (engine_impl.hpp: sooner_contact), so a run gives the same bits with or without the
// screen; why and what it measured: docs/decisions-ls.md.
#pragma once
#include <cstdint>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

#include "generate/ls/engine.hpp"
#include "generate/ls/pair_prediction.hpp"
#include "geometry/periodic_image.hpp"

namespace granpack::ls {

// True when j certainly cannot touch i before j's own pending event: opening for ever, or cannot_beat with
// the limit of j's event alone. Then sooner_contact(r, ...) is kNever whatever `best` is (cannot_beat only
// strengthens as its limit falls), so the predictions screen their candidates with it first, without a branch
// per candidate: near jamming the signs of a and b are coin flips, and a mispredicted branch cost more than
// the arithmetic. The survivors get the exact test in their original order: the same result to the bit.
[[gnu::always_inline]] inline bool screened_out(const double r[3], const Body& bi, const Body& bj, double sigma,
                                                double rate, double t0) {
  const double v[3] = {bi.v[0] - bj.v[0], bi.v[1] - bj.v[1], bi.v[2] - bj.v[2]};
  const ContactCoefficients k = contact_coefficients(r, v, sigma, rate);
  return ((k.b >= 0.0) & (k.a >= 0.0)) | cannot_beat(k.a, k.b, k.c, bj.event_time - t0);
}

// x_i minus the nearest image of j's position now: the listed predictions' relative position.
[[gnu::always_inline]] inline void nearest_relative(const double xi[3], const Body& bj, double t0, double r[3]) {
  double xj[3];
  bj.position_at(t0, xj);
  r[0] = nearest_image_branchless(xi[0] - xj[0]);
  r[1] = nearest_image_branchless(xi[1] - xj[1]);
  r[2] = nearest_image_branchless(xi[2] - xj[2]);
}

// predict_listed's screen over a whole neighbour list: writes the candidates that survive screened_out (with
// the nearest image as nearest_image_branchless takes it) to `kept`, in list order, and returns how many.
inline std::uint32_t screen_list_scalar(const Body* body, const std::uint32_t* list, std::uint32_t begin,
                                        std::uint32_t count, const double xi[3], const Body& bi, double sigma,
                                        double rate, double t0, std::uint32_t* kept, std::uint32_t n_kept) {
  for (std::uint32_t s = begin; s < count; ++s) {
    const Body& bj = body[list[s]];
    double r[3];
    nearest_relative(xi, bj, t0, r);
    kept[n_kept] = list[s];
    n_kept += !screened_out(r, bi, bj, sigma, rate, t0);
  }
  return n_kept;
}

#ifdef __SSE2__
// The screen two candidates at a time, in SSE2 lanes: every lane does the scalar screen's operations in the
// same order (packed and scalar IEEE arithmetic round alike; no fused multiply-add in either), so exactly the
// same candidates survive (tests/generate/test_generate_ls_kernels.cpp compares the two bit for bit).
struct TwoLanes {
  __m128d x0, x1, x2, v0, v1, v2, event;  // the candidates' positions now, velocities, pending events
};

// Loads two bodies into lanes (0: p, 1: q), positions brought to t0 as Body::position_at does. Body is one
// aligned line: x0 x1 | x2 t | v0 v1 | v2 event_time (loaded unaligned all the same: no cost when aligned).
[[gnu::always_inline]] inline TwoLanes load_two(const Body& p, const Body& q, __m128d now) {
  const __m128d p01 = _mm_loadu_pd(&p.x[0]), q01 = _mm_loadu_pd(&q.x[0]);
  const __m128d p2t = _mm_loadu_pd(&p.x[2]), q2t = _mm_loadu_pd(&q.x[2]);
  const __m128d pv01 = _mm_loadu_pd(&p.v[0]), qv01 = _mm_loadu_pd(&q.v[0]);
  const __m128d pv2e = _mm_loadu_pd(&p.v[2]), qv2e = _mm_loadu_pd(&q.v[2]);
  const __m128d dt = _mm_sub_pd(now, _mm_unpackhi_pd(p2t, q2t));
  TwoLanes l;
  l.v0 = _mm_unpacklo_pd(pv01, qv01);
  l.v1 = _mm_unpackhi_pd(pv01, qv01);
  l.v2 = _mm_unpacklo_pd(pv2e, qv2e);
  l.event = _mm_unpackhi_pd(pv2e, qv2e);
  l.x0 = _mm_add_pd(_mm_unpacklo_pd(p01, q01), _mm_mul_pd(l.v0, dt));
  l.x1 = _mm_add_pd(_mm_unpackhi_pd(p01, q01), _mm_mul_pd(l.v1, dt));
  l.x2 = _mm_add_pd(_mm_unpacklo_pd(p2t, q2t), _mm_mul_pd(l.v2, dt));
  return l;
}

// screened_out in two lanes (contact_coefficients and cannot_beat written out per lane, in their order), from
// r (x_i minus the image of x_j): bit k of the result set if lane k is out.
struct ScreenConstants {
  ScreenConstants(const Body& bi, double sigma, double rate, double t0)
      : now(_mm_set1_pd(t0)), sr(_mm_set1_pd(sigma * rate)), rr(_mm_set1_pd(rate * rate)),
        ss(_mm_set1_pd(sigma * sigma)), vi0(_mm_set1_pd(bi.v[0])), vi1(_mm_set1_pd(bi.v[1])),
        vi2(_mm_set1_pd(bi.v[2])) {}
  __m128d now, sr, rr, ss, vi0, vi1, vi2;
};
[[gnu::always_inline]] inline int screened_out_two(__m128d r0, __m128d r1, __m128d r2, const TwoLanes& l,
                                                   const ScreenConstants& k) {
  const __m128d zero = _mm_setzero_pd(), minus_two = _mm_set1_pd(-2.0);
  const __m128d vx = _mm_sub_pd(k.vi0, l.v0), vy = _mm_sub_pd(k.vi1, l.v1), vz = _mm_sub_pd(k.vi2, l.v2);
  const __m128d b = _mm_sub_pd(_mm_add_pd(_mm_add_pd(_mm_mul_pd(r0, vx), _mm_mul_pd(r1, vy)), _mm_mul_pd(r2, vz)), k.sr);
  const __m128d a = _mm_sub_pd(_mm_add_pd(_mm_add_pd(_mm_mul_pd(vx, vx), _mm_mul_pd(vy, vy)), _mm_mul_pd(vz, vz)), k.rr);
  const __m128d c = _mm_sub_pd(_mm_add_pd(_mm_add_pd(_mm_mul_pd(r0, r0), _mm_mul_pd(r1, r1)), _mm_mul_pd(r2, r2)), k.ss);
  const __m128d opening = _mm_and_pd(_mm_cmpge_pd(b, zero), _mm_cmpge_pd(a, zero));
  const __m128d bound = _mm_mul_pd(_mm_mul_pd(minus_two, b), _mm_sub_pd(l.event, k.now));
  const __m128d late = _mm_and_pd(_mm_and_pd(_mm_cmpgt_pd(a, zero), _mm_cmpgt_pd(c, zero)),
                                  _mm_and_pd(_mm_cmplt_pd(b, zero), _mm_cmpge_pd(c, bound)));
  return _mm_movemask_pd(_mm_or_pd(opening, late));
}

inline std::uint32_t screen_list(const Body* body, const std::uint32_t* list, std::uint32_t count, const double xi[3],
                                 const Body& bi, double sigma, double rate, double t0, std::uint32_t* kept) {
  const ScreenConstants k(bi, sigma, rate, t0);
  const __m128d half = _mm_set1_pd(0.5), minus_half = _mm_set1_pd(-0.5), one = _mm_set1_pd(1.0);
  const __m128d xi0 = _mm_set1_pd(xi[0]), xi1 = _mm_set1_pd(xi[1]), xi2 = _mm_set1_pd(xi[2]);
  const auto image = [&](__m128d d) {  // nearest_image_branchless: d - (1 if d > 1/2, -1 if d < -1/2, else +0)
    const __m128d shift = _mm_sub_pd(_mm_and_pd(_mm_cmpgt_pd(d, half), one), _mm_and_pd(_mm_cmplt_pd(d, minus_half), one));
    return _mm_sub_pd(d, shift);
  };
  std::uint32_t n_kept = 0, s = 0;
  for (; s + 2 <= count; s += 2) {
    const TwoLanes l = load_two(body[list[s]], body[list[s + 1]], k.now);
    const int out = screened_out_two(image(_mm_sub_pd(xi0, l.x0)), image(_mm_sub_pd(xi1, l.x1)),
                                     image(_mm_sub_pd(xi2, l.x2)), l, k);
    kept[n_kept] = list[s];
    n_kept += !(out & 1);
    kept[n_kept] = list[s + 1];
    n_kept += !(out & 2);
  }
  return screen_list_scalar(body, list, s, count, xi, bi, sigma, rate, t0, kept, n_kept);
}
#else
inline std::uint32_t screen_list(const Body* body, const std::uint32_t* list, std::uint32_t count, const double xi[3],
                                 const Body& bi, double sigma, double rate, double t0, std::uint32_t* kept) {
  return screen_list_scalar(body, list, 0, count, xi, bi, sigma, rate, t0, kept, 0);
}
#endif

}  // namespace granpack::ls
