// The Kolmogorov-Smirnov distance to a k-gamma by branch and bound over the order statistics: the
// distribution function (GSL's incomplete gamma) is evaluated, and the sample put in order, only where a value
// could set the distance.
#include <algorithm>
#include <limits>
#include <queue>
#include <utility>

#include "analyze/kgamma.hpp"

namespace granpack {

namespace {

// Why the result is bit for bit that of evaluating F at every sorted value x_i:
// - D is the max of the terms (i+1)/n - F_i and F_i - i/n, started at +0. A max is exact and independent of
//   order, so leaving out terms that do not exceed the max of the rest changes no bit.
// - Inside a run a < j < b, F monotone gives F_a <= F_j <= F_b, and i/n rounds monotonically in i, so every
//   term there is at most the run's bound max(b/n - F_a, F_b - (a+1)/n).
// - GSL's F is monotone only to within its error. A run is left out only when its bound is kSlack below
//   the distance found; kSlack is far above that error, and the bound's own rounding, for k <= kPruneMaxK.
//   For larger k GSL's series lose digits and F can step back by more: every value is evaluated, as for
//   non-finite values or vmin (a NaN sorts anywhere, so the F_i are not monotone), and as soon as an
//   evaluated F steps back by more than kNoise.
// - The sample is not sorted: a run's inner positions hold its order statistics in some order, and
//   nth_element on them places the midpoint's. Values that compare equal have equal F (+0 and -0 too), so
//   each F_i is the sorted sample's, and the fallback's sort of the permuted sample is the same sequence.
// Largest bound first makes the distance found grow early, so that most runs are left out.
constexpr double kSlack = 1e-9;
constexpr double kNoise = 1e-12;
constexpr double kPruneMaxK = 1e3;

void add_terms(double& d, std::size_t i, double F, double n) {
  d = std::max({d, double(i + 1) / n - F, F - double(i) / n});
}

// lo <= x <= hi to within kNoise; false when any is NaN.
bool ordered(double lo, double x, double hi) { return x >= lo - kNoise && x <= hi + kNoise; }

double every_value(std::vector<double>& v, double k, double chi, double vmin, std::size_t& evaluations) {
  std::sort(v.begin(), v.end());
  const double n = double(v.size());
  double d = 0;
  for (std::size_t i = 0; i < v.size(); ++i) add_terms(d, i, kgamma_cdf(v[i], k, chi, vmin), n);
  evaluations += v.size();
  return d;
}

struct Run {
  double bound;  // no term strictly inside (a, b) exceeds it
  std::size_t a, b;
  double Fa, Fb;
  bool operator<(const Run& o) const { return bound < o.bound; }
};

double branch_and_bound(std::vector<double>& v, double k, double chi, double vmin, std::size_t& evaluations) {
  const double n = double(v.size());
  const std::size_t last = v.size() - 1;
  auto F = [&](std::size_t i) { return ++evaluations, kgamma_cdf(v[i], k, chi, vmin); };
  std::nth_element(v.begin(), v.begin(), v.end());
  std::nth_element(v.begin() + 1, v.begin() + last, v.end());
  const double F0 = F(0), Flast = F(last);
  if (!ordered(F0, F0, Flast)) return every_value(v, k, chi, vmin, evaluations);
  double d = 0;
  add_terms(d, 0, F0, n);
  add_terms(d, last, Flast, n);
  std::priority_queue<Run> runs;
  auto push = [&](std::size_t a, double Fa, std::size_t b, double Fb) {
    if (b - a >= 2) runs.push({std::max(double(b) / n - Fa, Fb - double(a + 1) / n), a, b, Fa, Fb});
  };
  push(0, F0, last, Flast);
  while (!runs.empty() && runs.top().bound + kSlack > d) {
    const Run r = runs.top();
    runs.pop();
    const std::size_t m = r.a + (r.b - r.a) / 2;
    std::nth_element(v.begin() + r.a + 1, v.begin() + m, v.begin() + r.b);
    const double Fm = F(m);
    if (!ordered(r.Fa, Fm, r.Fb)) return every_value(v, k, chi, vmin, evaluations);
    add_terms(d, m, Fm, n);
    push(r.a, r.Fa, m, Fm);
    push(m, Fm, r.b, r.Fb);
  }
  return d;
}

}  // namespace

namespace detail {

double ks_distance_kgamma(std::vector<double> v, double k, double chi, double vmin, std::size_t& evaluations) {
  evaluations = 0;
  if (v.empty() || !(k > 0) || !(chi > 0) || !std::isfinite(k) || !std::isfinite(chi))
    return std::numeric_limits<double>::quiet_NaN();
  const bool prune = v.size() >= 3 && k <= kPruneMaxK && std::isfinite(vmin) &&
                     std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
  return prune ? branch_and_bound(v, k, chi, vmin, evaluations) : every_value(v, k, chi, vmin, evaluations);
}

}  // namespace detail

double ks_distance_kgamma(std::vector<double> v, double k, double chi, double vmin) {
  std::size_t evaluations;
  return detail::ks_distance_kgamma(std::move(v), k, chi, vmin, evaluations);
}

}  // namespace granpack
