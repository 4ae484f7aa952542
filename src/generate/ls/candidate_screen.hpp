// The screen every LS prediction runs over its candidates before the exact contact test: the candidates
// that certainly cannot touch the particle before their own pending event are dropped without a branch per
// candidate (near jamming the signs it tests are coin flips, and a mispredicted branch cost more than the
// arithmetic), four at a time in AVX lanes where the processor has them (chosen at run time), else two at a
// time in SSE2 lanes. The survivors go, in their order, to the engine's exact test (engine_impl.hpp:
// sooner_contact), so a run gives the same bits with or without the screen, and whichever lanes it ran in;
// why and what it measured: docs/decisions-ls.md.
#pragma once
#include <cstdint>
#ifdef __SSE2__
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define GRANPACK_LS_AVX_SCREEN 1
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

// x_i minus the image of j's position now: the cell predictions' relative position.
[[gnu::always_inline]] inline void image_relative(const double xi[3], const Body& bj, std::uint8_t image, double t0,
                                                  double r[3]) {
  double off[3];
  image_offset(image, off);
  double xj[3];
  bj.position_at(t0, xj);
  r[0] = xi[0] - (xj[0] + off[0]);  // written out: GCC -O2 keeps a 3-trip loop rolled
  r[1] = xi[1] - (xj[1] + off[1]);
  r[2] = xi[2] - (xj[2] + off[2]);
}

// predict_cells' screen over its gathered candidates: writes the positions (in `cand`) of those that survive
// screened_out to `kept`, in order, and returns how many.
inline std::uint32_t screen_cells_scalar(const Body* body, const CellCandidate* cand, std::uint32_t begin,
                                         std::uint32_t count, const double xi[3], const Body& bi, double sigma,
                                         double rate, double t0, std::uint32_t* kept, std::uint32_t n_kept) {
  for (std::uint32_t s = begin; s < count; ++s) {
    const Body& bj = body[cand[s].j];
    double r[3];
    image_relative(xi, bj, cand[s].image, t0, r);
    kept[n_kept] = s;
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

inline std::uint32_t screen_list_sse2(const Body* body, const std::uint32_t* list, std::uint32_t count,
                                      const double xi[3], const Body& bi, double sigma, double rate, double t0,
                                      std::uint32_t* kept) {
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

inline std::uint32_t screen_cells_sse2(const Body* body, const CellCandidate* cand, std::uint32_t count,
                                       const double xi[3], const Body& bi, double sigma, double rate, double t0,
                                       std::uint32_t* kept) {
  const ScreenConstants k(bi, sigma, rate, t0);
  const __m128d xi0 = _mm_set1_pd(xi[0]), xi1 = _mm_set1_pd(xi[1]), xi2 = _mm_set1_pd(xi[2]);
  std::uint32_t n_kept = 0, s = 0;
  for (; s + 2 <= count; s += 2) {
    const TwoLanes l = load_two(body[cand[s].j], body[cand[s + 1].j], k.now);
    double p[3], q[3];
    image_offset(cand[s].image, p);
    image_offset(cand[s + 1].image, q);
    // r = xi - (xj + offset), as image_relative has it
    const __m128d r0 = _mm_sub_pd(xi0, _mm_add_pd(l.x0, _mm_set_pd(q[0], p[0])));
    const __m128d r1 = _mm_sub_pd(xi1, _mm_add_pd(l.x1, _mm_set_pd(q[1], p[1])));
    const __m128d r2 = _mm_sub_pd(xi2, _mm_add_pd(l.x2, _mm_set_pd(q[2], p[2])));
    const int out = screened_out_two(r0, r1, r2, l, k);
    kept[n_kept] = s;
    n_kept += !(out & 1);
    kept[n_kept] = s + 1;
    n_kept += !(out & 2);
  }
  return screen_cells_scalar(body, cand, s, count, xi, bi, sigma, rate, t0, kept, n_kept);
}
#endif

#ifdef GRANPACK_LS_AVX_SCREEN
// The screen four candidates at a time, in AVX lanes, compiled for AVX function by function (gnu::target) and
// run only where the processor has it (cpu_has_avx): lane by lane the scalar screen's operations in its order,
// with no fused multiply-add (AVX alone has none), so exactly the same candidates survive. A last group of
// fewer than four is padded with copies of its first candidate, whose lanes are then dropped.
inline bool cpu_has_avx() { return __builtin_cpu_supports("avx"); }

struct FourLanes {
  __m256d x0, x1, x2, v0, v1, v2, event;
};

// Transposes four 4-double rows (lane k: row k) into four columns.
struct Columns {
  __m256d c0, c1, c2, c3;
};
[[gnu::target("avx"), gnu::always_inline]] inline Columns transpose(__m256d p, __m256d q, __m256d r, __m256d s) {
  const __m256d pq02 = _mm256_unpacklo_pd(p, q), pq13 = _mm256_unpackhi_pd(p, q);  // p0 q0 p2 q2 | p1 q1 p3 q3
  const __m256d rs02 = _mm256_unpacklo_pd(r, s), rs13 = _mm256_unpackhi_pd(r, s);
  return {_mm256_permute2f128_pd(pq02, rs02, 0x20), _mm256_permute2f128_pd(pq13, rs13, 0x20),
          _mm256_permute2f128_pd(pq02, rs02, 0x31), _mm256_permute2f128_pd(pq13, rs13, 0x31)};
}

// Four bodies in lanes 0..3, positions brought to t0 as Body::position_at does (each Body is two rows:
// x0 x1 x2 t | v0 v1 v2 event_time).
[[gnu::target("avx"), gnu::always_inline]] inline FourLanes load_four(const Body& p, const Body& q, const Body& r,
                                                                      const Body& s, __m256d now) {
  const Columns x = transpose(_mm256_loadu_pd(&p.x[0]), _mm256_loadu_pd(&q.x[0]), _mm256_loadu_pd(&r.x[0]),
                              _mm256_loadu_pd(&s.x[0]));
  const Columns v = transpose(_mm256_loadu_pd(&p.v[0]), _mm256_loadu_pd(&q.v[0]), _mm256_loadu_pd(&r.v[0]),
                              _mm256_loadu_pd(&s.v[0]));
  const __m256d dt = _mm256_sub_pd(now, x.c3);
  FourLanes l;
  l.v0 = v.c0;
  l.v1 = v.c1;
  l.v2 = v.c2;
  l.event = v.c3;
  l.x0 = _mm256_add_pd(x.c0, _mm256_mul_pd(l.v0, dt));
  l.x1 = _mm256_add_pd(x.c1, _mm256_mul_pd(l.v1, dt));
  l.x2 = _mm256_add_pd(x.c2, _mm256_mul_pd(l.v2, dt));
  return l;
}

struct FourConstants {
  __m256d now, sr, rr, ss, vi0, vi1, vi2, xi0, xi1, xi2;
};
[[gnu::target("avx"), gnu::always_inline]] inline FourConstants four_constants(const Body& bi, const double xi[3],
                                                                               double sigma, double rate, double t0) {
  return {_mm256_set1_pd(t0),        _mm256_set1_pd(sigma * rate), _mm256_set1_pd(rate * rate),
          _mm256_set1_pd(sigma * sigma), _mm256_set1_pd(bi.v[0]),   _mm256_set1_pd(bi.v[1]),
          _mm256_set1_pd(bi.v[2]),   _mm256_set1_pd(xi[0]),         _mm256_set1_pd(xi[1]),
          _mm256_set1_pd(xi[2])};
}

// screened_out in four lanes, from r (x_i minus the image of x_j): bit k of the result set if lane k is out.
[[gnu::target("avx"), gnu::always_inline]] inline int screened_out_four(__m256d r0, __m256d r1, __m256d r2,
                                                                        const FourLanes& l, const FourConstants& k) {
  const __m256d zero = _mm256_setzero_pd(), minus_two = _mm256_set1_pd(-2.0);
  const __m256d vx = _mm256_sub_pd(k.vi0, l.v0), vy = _mm256_sub_pd(k.vi1, l.v1), vz = _mm256_sub_pd(k.vi2, l.v2);
  const __m256d b = _mm256_sub_pd(
      _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(r0, vx), _mm256_mul_pd(r1, vy)), _mm256_mul_pd(r2, vz)), k.sr);
  const __m256d a = _mm256_sub_pd(
      _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(vx, vx), _mm256_mul_pd(vy, vy)), _mm256_mul_pd(vz, vz)), k.rr);
  const __m256d c = _mm256_sub_pd(
      _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(r0, r0), _mm256_mul_pd(r1, r1)), _mm256_mul_pd(r2, r2)), k.ss);
  const __m256d opening = _mm256_and_pd(_mm256_cmp_pd(b, zero, _CMP_GE_OQ), _mm256_cmp_pd(a, zero, _CMP_GE_OQ));
  const __m256d bound = _mm256_mul_pd(_mm256_mul_pd(minus_two, b), _mm256_sub_pd(l.event, k.now));
  const __m256d late =
      _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(a, zero, _CMP_GT_OQ), _mm256_cmp_pd(c, zero, _CMP_GT_OQ)),
                    _mm256_and_pd(_mm256_cmp_pd(b, zero, _CMP_LT_OQ), _mm256_cmp_pd(c, bound, _CMP_GE_OQ)));
  return _mm256_movemask_pd(_mm256_or_pd(opening, late));
}

// nearest_image_branchless in four lanes: d - (1 if d > 1/2, -1 if d < -1/2, else +0).
[[gnu::target("avx"), gnu::always_inline]] inline __m256d nearest_image_four(__m256d d) {
  const __m256d one = _mm256_set1_pd(1.0);
  const __m256d shift = _mm256_sub_pd(_mm256_and_pd(_mm256_cmp_pd(d, _mm256_set1_pd(0.5), _CMP_GT_OQ), one),
                                      _mm256_and_pd(_mm256_cmp_pd(d, _mm256_set1_pd(-0.5), _CMP_LT_OQ), one));
  return _mm256_sub_pd(d, shift);
}

// The lanes of a group of `left` candidates that are padding (set bits are dropped).
inline int padding_lanes(std::uint32_t left) { return left >= 4 ? 0 : (0xF << left) & 0xF; }

// Appends the group's survivors (lane order) to kept; `index` gives what is stored per lane.
template <class Index>
[[gnu::always_inline]] inline std::uint32_t keep_four(int out, Index index, std::uint32_t* kept, std::uint32_t n_kept) {
  kept[n_kept] = index(0);
  n_kept += !(out & 1);
  kept[n_kept] = index(1);
  n_kept += !(out & 2);
  kept[n_kept] = index(2);
  n_kept += !(out & 4);
  kept[n_kept] = index(3);
  n_kept += !(out & 8);
  return n_kept;
}

// screen_list in four lanes. kept needs room for count + 3 entries (padding lanes are written, not counted).
[[gnu::target("avx")]] inline std::uint32_t screen_list_avx(const Body* body, const std::uint32_t* list,
                                                            std::uint32_t count, const double xi[3], const Body& bi,
                                                            double sigma, double rate, double t0, std::uint32_t* kept) {
  const FourConstants k = four_constants(bi, xi, sigma, rate, t0);
  std::uint32_t n_kept = 0;
  for (std::uint32_t s = 0; s < count; s += 4) {
    const std::uint32_t left = count - s;
    const std::uint32_t j[4] = {list[s], left > 1 ? list[s + 1] : list[s], left > 2 ? list[s + 2] : list[s],
                                left > 3 ? list[s + 3] : list[s]};
    const FourLanes l = load_four(body[j[0]], body[j[1]], body[j[2]], body[j[3]], k.now);
    const int out = screened_out_four(nearest_image_four(_mm256_sub_pd(k.xi0, l.x0)),
                                      nearest_image_four(_mm256_sub_pd(k.xi1, l.x1)),
                                      nearest_image_four(_mm256_sub_pd(k.xi2, l.x2)), l, k) |
                    padding_lanes(left);
    n_kept = keep_four(out, [&](int q) { return j[q]; }, kept, n_kept);
  }
  return n_kept;
}

// The 27 image offsets as rows (x, y, z, 0), exactly image_offset's values.
struct ImageOffsetRows {
  alignas(32) double row[27][4];
  ImageOffsetRows() {
    for (int code = 0; code < 27; ++code) {
      image_offset(std::uint8_t(code), row[code]);
      row[code][3] = 0.0;
    }
  }
};
inline const ImageOffsetRows kImageOffsetRows;

// screen_cells in four lanes. kept needs room for count + 3 entries.
[[gnu::target("avx")]] inline std::uint32_t screen_cells_avx(const Body* body, const CellCandidate* cand,
                                                             std::uint32_t count, const double xi[3], const Body& bi,
                                                             double sigma, double rate, double t0, std::uint32_t* kept) {
  const FourConstants k = four_constants(bi, xi, sigma, rate, t0);
  std::uint32_t n_kept = 0;
  for (std::uint32_t s = 0; s < count; s += 4) {
    const std::uint32_t left = count - s;
    const std::uint32_t c[4] = {s, left > 1 ? s + 1 : s, left > 2 ? s + 2 : s, left > 3 ? s + 3 : s};
    const FourLanes l = load_four(body[cand[c[0]].j], body[cand[c[1]].j], body[cand[c[2]].j], body[cand[c[3]].j], k.now);
    const Columns off = transpose(_mm256_load_pd(kImageOffsetRows.row[cand[c[0]].image]),
                                  _mm256_load_pd(kImageOffsetRows.row[cand[c[1]].image]),
                                  _mm256_load_pd(kImageOffsetRows.row[cand[c[2]].image]),
                                  _mm256_load_pd(kImageOffsetRows.row[cand[c[3]].image]));
    // r = xi - (xj + offset), as image_relative has it
    const __m256d r0 = _mm256_sub_pd(k.xi0, _mm256_add_pd(l.x0, off.c0));
    const __m256d r1 = _mm256_sub_pd(k.xi1, _mm256_add_pd(l.x1, off.c1));
    const __m256d r2 = _mm256_sub_pd(k.xi2, _mm256_add_pd(l.x2, off.c2));
    const int out = screened_out_four(r0, r1, r2, l, k) | padding_lanes(left);
    n_kept = keep_four(out, [&](int q) { return c[q]; }, kept, n_kept);
  }
  return n_kept;
}
#endif

// The screens as the engine calls them: four lanes if `four_lanes` (only ever set from cpu_has_avx), else
// two where SSE2 is compiled in, else one. kept needs room for count + 3 entries.
inline std::uint32_t screen_list(const Body* body, const std::uint32_t* list, std::uint32_t count, const double xi[3],
                                 const Body& bi, double sigma, double rate, double t0, std::uint32_t* kept,
                                 bool four_lanes) {
#ifdef GRANPACK_LS_AVX_SCREEN
  if (four_lanes) return screen_list_avx(body, list, count, xi, bi, sigma, rate, t0, kept);
#endif
  (void)four_lanes;
#ifdef __SSE2__
  return screen_list_sse2(body, list, count, xi, bi, sigma, rate, t0, kept);
#else
  return screen_list_scalar(body, list, 0, count, xi, bi, sigma, rate, t0, kept, 0);
#endif
}

inline std::uint32_t screen_cells(const Body* body, const CellCandidate* cand, std::uint32_t count, const double xi[3],
                                  const Body& bi, double sigma, double rate, double t0, std::uint32_t* kept,
                                  bool four_lanes) {
#ifdef GRANPACK_LS_AVX_SCREEN
  if (four_lanes) return screen_cells_avx(body, cand, count, xi, bi, sigma, rate, t0, kept);
#endif
  (void)four_lanes;
#ifdef __SSE2__
  return screen_cells_sse2(body, cand, count, xi, bi, sigma, rate, t0, kept);
#else
  return screen_cells_scalar(body, cand, 0, count, xi, bi, sigma, rate, t0, kept, 0);
#endif
}

// Whether this processor runs the four-lane screens (the engine asks once).
inline bool four_lane_screen_available() {
#ifdef GRANPACK_LS_AVX_SCREEN
  return cpu_has_avx();
#else
  return false;
#endif
}

}  // namespace granpack::ls
