#include "analyze/voronoi_cell.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "analyze/voronoi_delaunay.hpp"
#include "util/error.hpp"

#if defined(__x86_64__) && defined(__GNUC__) && !defined(GRANPACK_VORONOI_SCALAR)
#include <immintrin.h>
#define GRANPACK_VORONOI_SIMD 1  // else one lane (also with -DGRANPACK_VORONOI_SCALAR: the portable path, to check it)
#endif

namespace granpack::voronoi_detail {

namespace {

constexpr double kU = std::numeric_limits<double>::epsilon() / 2;  // unit round-off

Point point(const Vec3& r) { return Point(r[0], r[1], r[2]); }

}  // namespace

ClippedCell::ClippedCell() { use_four_lanes(true); }

bool ClippedCell::use_four_lanes(bool on) {
#ifdef GRANPACK_VORONOI_SIMD
  four_lanes_ = on && __builtin_cpu_supports("avx");
#else
  four_lanes_ = false;
#endif
  return four_lanes_ == on;
}

void ClippedCell::grow_vertices() {
  if (capacity_ >= kMaxVertices) throw Error("voronoi: a cell with more than 65536 vertices");
  capacity_ = std::max<std::size_t>(64, 2 * capacity_);
  for (auto* v : {&vx_, &vy_, &vz_, &err_, &v2_}) v->resize(capacity_ + 4);  // + padding
  tri_.resize(capacity_), state_.resize(capacity_ + 4), cut_.resize(capacity_), hole_.resize(3 * capacity_);
}

void ClippedCell::reset(double half) {
  if (capacity_ == 0) grow_vertices();
  if (plane_capacity_ == 0) plane_capacity_ = 128, twin_.assign(plane_capacity_ * plane_capacity_, 0);
  exact_tests_ = exact_vertices_ = 0;
  half_ = half;
  planes_.clear();
  for (int k = 0; k < 3; ++k)
    for (double s : {1.0, -1.0}) {
      Vec3 r = Vec3::Zero();
      r[k] = 2 * s * half;
      planes_.push_back({r, r.squaredNorm(), 2 * half, 2 * half});
    }
  // Corner (sx, sy, sz) half lies on the planes 0|1, 2|3, 4|5; counterclockwise when the normals' det > 0.
  count_ = 0;
  for (int sx : {1, -1})
    for (int sy : {1, -1})
      for (int sz : {1, -1}) {
        const std::size_t t = count_++;
        const std::uint16_t X = sx > 0 ? 0 : 1, Y = sy > 0 ? 2 : 3, Z = sz > 0 ? 4 : 5;
        const bool ccw = sx * sy * sz > 0;
        tri_[t][0] = X, tri_[t][1] = ccw ? Y : Z, tri_[t][2] = ccw ? Z : Y;
        vx_[t] = sx * half, vy_[t] = sy * half, vz_[t] = sz * half;
        err_[t] = 8 * kU * half;  // the corner is exact; the dot product's own rounding
        v2_[t] = 3 * half * half;
        set_twins(t);
      }
  update_radius();
}

// A vertex on a face of the initial cube has |v| >= half; a cell inside the cube's half-size shell has
// |v| <= sqrt 3 half / 2 (the grain's own images clip it to |x|_inf <= half / 2).
bool ClippedCell::unbounded() const { return radius_ > 0.95 * half_; }

void ClippedCell::set_twins(std::size_t t) {
  const std::uint16_t a = tri_[t][0], b = tri_[t][1], c = tri_[t][2];
  const auto id = static_cast<std::uint16_t>(t);
  const std::size_t S = plane_capacity_;
  twin_[a * S + b] = id, twin_[b * S + c] = id, twin_[c * S + a] = id;
}

void ClippedCell::update_radius() {
  // max |v| with its error: vertices are within 1e-11 of their size (add_vertex's bounds with
  // |a||b||c| / det below kFlatness and planes within twice the radius), the square root within 1u.
  double v2 = 0;
  const double* p = v2_.data();
  for (std::size_t t = 0; t < count_; ++t) v2 = v2 > p[t] ? v2 : p[t];
  radius_ = std::sqrt(v2) * (1 + 1e-9);
  for (std::size_t t = count_; t % 4; ++t) vx_[t] = vy_[t] = vz_[t] = err_[t] = 0;  // padding: never cut
}

// The vertex of planes a, b, c (counterclockwise) into triangle slot `slot` (== count_: appended): the
// circumcentre of the seed and r_a, r_b, r_c, with a bound on its error. Floating point when the three
// normals are far from coplanar (|a||b||c| / det below kFlatness, as in voronoi_delaunay.hpp), exact
// rationals (then rounded) otherwise.
void ClippedCell::add_vertex(std::uint16_t a, std::uint16_t b, std::uint16_t c, std::size_t slot) {
  const Plane &A = planes_[a], &B = planes_[b], &C = planes_[c];
  const Vec3 bc = B.r.cross(C.r);
  const double D = A.r.dot(bc), size = A.norm * B.norm * C.norm;
  Vec3 v;
  double delta;  // bound on |v - exact vertex|_inf
  if (size < kFlatness * D) {
    const double half_inverse = 0.5 / D;
    v = (A.r2 * bc + B.r2 * C.r.cross(A.r) + C.r2 * A.r.cross(B.r)) * half_inverse;
    // Twice the first-order bound: the numerator within 8u of the sum of its terms' magnitudes, at most
    // |a||b||c| (|a| + |b| + |c|), and the determinant within 5u of at most sqrt 3 |a||b||c| (|v|_1 >= |v|);
    // the reciprocal and the product add 2u of |v|.
    delta = kU * (2 * size * half_inverse) * (8 * (A.norm + B.norm + C.norm) + 21 * v.cwiseAbs().sum()) +
            2 * kU * v.cwiseAbs().maxCoeff();
  } else {
    const Point O(0, 0, 0), PA = point(A.r), PB = point(B.r), PC = point(C.r);
    if (CGAL::orientation(O, PA, PB, PC) != CGAL::POSITIVE)
      throw Error("voronoi: internal error: a cell vertex on coplanar normals");
    v = exact_circumcentre(O, PA, PB, PC);
    delta = kU * v.cwiseAbs().maxCoeff();
    ++exact_vertices_;
  }
  if (slot == count_) {
    if (count_ == capacity_) grow_vertices();
    ++count_;
  }
  tri_[slot][0] = a, tri_[slot][1] = b, tri_[slot][2] = c;
  vx_[slot] = v[0], vy_[slot] = v[1], vz_[slot] = v[2];
  const double vinf = v.cwiseAbs().maxCoeff();
  err_[slot] = delta + 8 * kU * vinf;
  v2_[slot] = v.squaredNorm();
  set_twins(slot);
}

void ClippedCell::move_vertex(std::size_t from, std::size_t to) {
  tri_[to][0] = tri_[from][0], tri_[to][1] = tri_[from][1], tri_[to][2] = tri_[from][2];
  vx_[to] = vx_[from], vy_[to] = vy_[from], vz_[to] = vz_[from];
  err_[to] = err_[from], v2_[to] = v2_[from];
  set_twins(to);
}

// d inside the circumsphere of the seed and triangle t's three planes, with the perturbation's tie-break:
// the cut's sign is F = 2 r_d.v - |r_d|^2 + w_d, affine in the weights through v, with
//   dF/dw_a = -det(r_d, r_b, r_c) / det(r_a, r_b, r_c)  (b, c alike),  dF/dw_d = 1,
// so when F vanishes the plane of smallest id with a non-zero coefficient decides (d's id is the largest).
bool ClippedCell::cuts_exactly(std::size_t t, std::uint16_t d) const {
  ++exact_tests_;
  const Point O(0, 0, 0), D = point(planes_[d].r);
  const auto& id = tri_[t];
  const Point P[3] = {point(planes_[id[0]].r), point(planes_[id[1]].r), point(planes_[id[2]].r)};
  const auto side = CGAL::side_of_bounded_sphere(O, P[0], P[1], P[2], D);
  if (side != CGAL::ON_BOUNDARY) return side == CGAL::ON_BOUNDED_SIDE;
  const int base = CGAL::orientation(O, P[0], P[1], P[2]);
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int i, int j) { return id[i] < id[j]; });
  for (int k : order) {
    Point Q[3] = {P[0], P[1], P[2]};
    Q[k] = D;
    const int s = -CGAL::orientation(O, Q[0], Q[1], Q[2]) * base;
    if (s != 0) return s > 0;
  }
  return true;
}

void ClippedCell::compact_planes() {
  std::vector<std::uint16_t> map(planes_.size(), 0xffff);
  for (std::size_t t = 0; t < count_; ++t) map[tri_[t][0]] = map[tri_[t][1]] = map[tri_[t][2]] = 0;
  std::size_t next = 0;
  for (std::size_t p = 0; p < planes_.size(); ++p)
    if (map[p] == 0) {
      map[p] = static_cast<std::uint16_t>(next);
      planes_[next++] = planes_[p];  // increasing ids stay increasing: the perturbation's order is kept
    }
  planes_.resize(next);
  if (2 * next > plane_capacity_) {  // still crowded: a larger table
    if (2 * plane_capacity_ > kMaxPlaneTable) throw Error("voronoi: a cell with more than 2048 faces");
    plane_capacity_ *= 2;
    twin_.assign(plane_capacity_ * plane_capacity_, 0);
  }
  for (std::size_t t = 0; t < count_; ++t) {
    for (auto& p : tri_[t]) p = map[p];
    set_twins(t);
  }
}

// The plane test of every vertex, one, two or four at a time: F = 2 r.v - |r|^2 > 0 means v is beyond the
// bisector. Its error: the vertex's (err, per unit |r|_1) and the rounding of |r|^2 and of the subtraction.
// States: 0 kept, 1 cut, 2 too close to call. Returns bit 0: some vertex cut, bit 1: some undecided. All
// widths do the same operations in the same order (no fused multiply-add), so they agree bit for bit.

#ifdef GRANPACK_VORONOI_SIMD
namespace {

// Byte k of kSpread[b] is bit k of b: four lane bits as four state bytes.
constexpr std::uint32_t spread(unsigned b) {
  return (b & 1) | (b & 2) << 7 | (b & 4) << 14 | (b & 8) << 21;
}
constexpr std::uint32_t kSpread[16] = {spread(0),  spread(1),  spread(2),  spread(3), spread(4),  spread(5),
                                       spread(6),  spread(7),  spread(8),  spread(9), spread(10), spread(11),
                                       spread(12), spread(13), spread(14), spread(15)};

}  // namespace

int ClippedCell::classify(const Vec3& r, double r2, double r1) {
  const __m128d X = _mm_set1_pd(r[0]), Y = _mm_set1_pd(r[1]), Z = _mm_set1_pd(r[2]), R2 = _mm_set1_pd(r2);
  const __m128d R1 = _mm_set1_pd(2 * r1), C0 = _mm_set1_pd(10 * kU * r2), sign = _mm_set1_pd(-0.0);
  const double *vx = vx_.data(), *vy = vy_.data(), *vz = vz_.data(), *err = err_.data();
  std::uint8_t* state = state_.data();
  int cuts = 0, open = 0;
  for (std::size_t t = 0; t < count_; t += 2) {
    const __m128d dot = _mm_add_pd(_mm_add_pd(_mm_mul_pd(X, _mm_loadu_pd(vx + t)), _mm_mul_pd(Y, _mm_loadu_pd(vy + t))),
                                   _mm_mul_pd(Z, _mm_loadu_pd(vz + t)));
    const __m128d F = _mm_sub_pd(_mm_add_pd(dot, dot), R2);
    const __m128d bound = _mm_add_pd(_mm_mul_pd(R1, _mm_loadu_pd(err + t)), C0);
    const int c = _mm_movemask_pd(_mm_cmpgt_pd(F, bound));
    const int k = _mm_movemask_pd(_mm_cmplt_pd(F, _mm_xor_pd(bound, sign)));
    const int o = 3 & ~(c | k);
    const std::uint16_t bytes = static_cast<std::uint16_t>(kSpread[c] | kSpread[o] << 1);
    __builtin_memcpy(state + t, &bytes, 2);
    cuts |= c, open |= o;
  }
  return (cuts ? 1 : 0) | (open ? 2 : 0);
}

[[gnu::target("avx")]] int ClippedCell::classify_avx(const Vec3& r, double r2, double r1) {
  const __m256d X = _mm256_set1_pd(r[0]), Y = _mm256_set1_pd(r[1]), Z = _mm256_set1_pd(r[2]);
  const __m256d R2 = _mm256_set1_pd(r2), R1 = _mm256_set1_pd(2 * r1), C0 = _mm256_set1_pd(10 * kU * r2);
  const __m256d sign = _mm256_set1_pd(-0.0);
  const double *vx = vx_.data(), *vy = vy_.data(), *vz = vz_.data(), *err = err_.data();
  std::uint8_t* state = state_.data();
  int cuts = 0, open = 0;
  for (std::size_t t = 0; t < count_; t += 4) {
    const __m256d dot = _mm256_add_pd(
        _mm256_add_pd(_mm256_mul_pd(X, _mm256_loadu_pd(vx + t)), _mm256_mul_pd(Y, _mm256_loadu_pd(vy + t))),
        _mm256_mul_pd(Z, _mm256_loadu_pd(vz + t)));
    const __m256d F = _mm256_sub_pd(_mm256_add_pd(dot, dot), R2);
    const __m256d bound = _mm256_add_pd(_mm256_mul_pd(R1, _mm256_loadu_pd(err + t)), C0);
    const int c = _mm256_movemask_pd(_mm256_cmp_pd(F, bound, _CMP_GT_OQ));
    const int k = _mm256_movemask_pd(_mm256_cmp_pd(F, _mm256_xor_pd(bound, sign), _CMP_LT_OQ));
    const int o = 15 & ~(c | k);
    const std::uint32_t bytes = kSpread[c] | kSpread[o] << 1;
    __builtin_memcpy(state + t, &bytes, 4);
    cuts |= c, open |= o;
  }
  return (cuts ? 1 : 0) | (open ? 2 : 0);
}
#else
int ClippedCell::classify(const Vec3& r, double r2, double r1) {
  const double R1 = 2 * r1, C0 = 10 * kU * r2;
  int found = 0;
  for (std::size_t t = 0; t < count_; ++t) {
    const double dot = r[0] * vx_[t] + r[1] * vy_[t] + r[2] * vz_[t];
    const double F = (dot + dot) - r2, bound = R1 * err_[t] + C0;
    const std::uint8_t s = F > bound ? 1 : F < -bound ? 0 : 2;
    state_[t] = s;
    found |= s;
  }
  return found;
}

int ClippedCell::classify_avx(const Vec3& r, double r2, double r1) { return classify(r, r2, r1); }
#endif

bool ClippedCell::clip(const Vec3& r) {
  if (planes_.size() == plane_capacity_) compact_planes();
  const auto d = static_cast<std::uint16_t>(planes_.size());
  const double r2 = r.squaredNorm(), r1 = r.cwiseAbs().sum();
  const int found = four_lanes_ ? classify_avx(r, r2, r1) : classify(r, r2, r1);
  if (!found) return false;  // every vertex clearly kept
  bool any = found & 1;
  planes_.push_back({r, r2, std::sqrt(r2), r1});  // plane d, dropped again if the exact tests keep all
  if (found & 2)
    for (std::size_t t = 0; t < count_; ++t)
      if (state_[t] == 2) any |= (state_[t] = cuts_exactly(t, d)) != 0;
  if (!any) {
    planes_.pop_back();
    return false;
  }
  // The hole's boundary: edges x -> y of cut triangles whose twin y -> x is kept.
  std::size_t cuts = 0, holes = 0;
  {
    const std::uint8_t* state = state_.data();
    const std::uint16_t* twin = twin_.data();
    const auto* tri = tri_.data();
    std::uint32_t *cut = cut_.data(), *hole = hole_.data();
    const std::size_t S = plane_capacity_, T = count_;
    for (std::size_t t = 0; t < T; ++t) {  // branch-free: which vertices are cut is a coin flip
      cut[cuts] = static_cast<std::uint32_t>(t);
      cuts += state[t] != 0;
    }
    for (std::size_t k = 0; k < cuts; ++k) {
      const auto& v = tri[cut[k]];
      for (int e = 0; e < 3; ++e) {
        const std::uint16_t p = v[e], q = v[e == 2 ? 0 : e + 1];
        hole[holes] = std::uint32_t(p) << 16 | q;
        holes += state[twin[q * S + p]] == 0;
      }
    }
  }
  if (cuts == count_) throw Error("voronoi: internal error: a bisector cut away the whole cell");
  // Fan the hole to d: new triangles into the cut slots first, then appended; slots left over are filled
  // from the end (largest first, so that the last triangle is never itself a slot still to free).
  for (std::size_t k = 0; k < holes; ++k) {
    const std::size_t slot = k < cuts ? cut_[k] : count_;
    add_vertex(static_cast<std::uint16_t>(hole_[k] >> 16), static_cast<std::uint16_t>(hole_[k] & 0xffff), d, slot);
  }
  for (std::size_t j = cuts; j-- > holes;) {
    const std::size_t slot = cut_[j], last = count_ - 1;
    if (slot != last) move_vertex(last, slot);
    --count_;
  }
  update_radius();
  return true;
}

// Sum over faces q of the pyramids from the seed: around face q the vertices run counterclockwise from
// triangle t (holding p -> q) to the twin of its edge, twin_[q][p]; each pyramid piece is
// (r_q / 2).((v - m) x (v' - m)) / 6 with m = r_q / 2, written with differences of nearby points.
double ClippedCell::volume() const {
  double sum = 0;
  const double *vx = vx_.data(), *vy = vy_.data(), *vz = vz_.data();
  const std::uint16_t* twin = twin_.data();
  const std::size_t S = plane_capacity_;
  for (std::size_t t = 0; t < count_; ++t) {
    const Vec3 v(vx[t], vy[t], vz[t]);
    const auto& id = tri_[t];
    for (int k = 0; k < 3; ++k) {
      const std::uint16_t p = id[k], q = id[k == 2 ? 0 : k + 1];
      const std::size_t u = twin[q * S + p];
      const Vec3 w(vx[u], vy[u], vz[u]);
      const Vec3& rq = planes_[q].r;
      sum += rq.dot((v - 0.5 * rq).cross(w - v));
    }
  }
  return sum / 12;
}

}  // namespace granpack::voronoi_detail
