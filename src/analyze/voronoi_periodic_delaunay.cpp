// The periodic Voronoi tessellation from a non-periodic Delaunay triangulation and a certified ghost layer.
//
// Certificate: the triangulation holds the real points and some of their periodic images. A tetrahedron
// touching a real point is a tetrahedron of the infinite periodic Delaunay triangulation when no periodic
// image lies strictly inside its circumsphere; the triangulation guarantees that for the images it holds, so
// only missing images matter. If every tetrahedron around a real point passes, the point's star, hence its
// Voronoi cell, is the periodic one (an image exactly on a sphere changes nothing: every vertex of the cell is
// then still at least as close to the point as to the image, and the cell is convex). Two tests:
//   - fast: the sphere lies inside the layer's region [-w, L + w)^3, where every image is present;
//   - else: search the images within the sphere with the cell grid, and insert those that are missing
//     (with a relative tolerance, so that images on the sphere are inserted rather than argued about).
// Insertion only replaces tetrahedra whose spheres held a new point, and every new tetrahedron touches a new
// vertex, so only those are numbered and checked again, until nothing is missing. A real point on the hull
// of the triangulation, or a sphere reaching half the box, doubles w and starts over (tiny N only).
//
// Width: w = width_factor times the mean spacing (L^3/N)^(1/3). Ghosts cost a share of the triangulation
// (~6 w / L of the points); a thin layer costs searches and fix-up insertions instead: kGhostWidthFactor is
// the fastest of the widths measured (docs/decisions.md, "Ghost-layer width").
#include <algorithm>
#include <cmath>
#include <memory>
#include <unordered_set>

#include "analyze/voronoi.hpp"
#include "analyze/voronoi_delaunay.hpp"
#include "geometry/cell_grid.hpp"
#include "geometry/periodic_ghosts.hpp"
#include "util/error.hpp"

namespace granpack {

namespace {

using namespace voronoi_detail;

std::uint64_t image_key(const PeriodicImage& m) {
  return (std::uint64_t(m.source) << 24) | (std::uint64_t(std::uint8_t(m.shift[0])) << 16) |
         (std::uint64_t(std::uint8_t(m.shift[1])) << 8) | std::uint64_t(std::uint8_t(m.shift[2]));
}

Point to_point(const Vec3& p) { return Point(p[0], p[1], p[2]); }

// One triangulation attempt with a fixed layer width; certify() reports what the attempt lacks.
class Attempt {
 public:
  Attempt(const Points& x, double L, double w)
      : x_(x), n_(x.size()), ghosts_(x, L, w), spacing_(std::cbrt(L * L * L / double(n_))) {
    const auto& images = ghosts_.images();
    std::vector<Point> points;
    points.reserve(n_ + images.size());
    for (const auto& p : x) points.push_back(to_point(p));
    for (const auto& m : images) points.push_back(to_point(ghosts_.position(m)));
    insert_sorted(dt_, points);
    wanted_.assign(points.size(), 0);
    std::fill(wanted_.begin(), wanted_.begin() + n_, 1);
  }

  // True when every real point's star is periodic-Delaunay; false when w must grow.
  bool certify() {
    if (real_on_hull()) return false;
    cells_ = number_cells(dt_, wanted_);
    std::vector<Delaunay::Cell_handle> check;  // after fix-ups: the new tetrahedra; at first: all of them
    for (bool first = true;; first = false) {
      std::vector<PeriodicImage> missing;
      const bool ok = first ? find_missing(dt_.finite_cell_handles(), missing) : find_missing(check, missing);
      if (!ok) return false;
      if (missing.empty()) return true;
      std::vector<Delaunay::Vertex_handle> added;
      Delaunay::Cell_handle hint;
      for (const auto& m : missing) {
        const auto v = dt_.insert(to_point(ghosts_.position(m)), hint);
        v->info() = static_cast<std::uint32_t>(wanted_.size());
        wanted_.push_back(0);
        hint = v->cell();
        added.push_back(v);
        ++fixups_;
      }
      check = number_new_cells(dt_, added, wanted_, cells_);
    }
  }

  void fill(VoronoiCells& out) {
    out.volume.assign(n_, 0.0);
    out.min_distance = std::sqrt(accumulate_volumes(dt_, wanted_, out.volume));
    out.has_cell.assign(n_, 1);
    out.ghosts = dt_.number_of_vertices() - n_;
    out.fixup_images = fixups_;
    out.ghost_width = ghosts_.width();
    out.exact_circumcentres = cells_.exact;
    out.tetrahedra = dt_.number_of_finite_cells();
  }

 private:
  bool real_on_hull() const {
    std::vector<Delaunay::Vertex_handle> hull;
    dt_.adjacent_vertices(dt_.infinite_vertex(), std::back_inserter(hull));
    for (auto v : hull)
      if (v->info() < n_) return true;
    return dt_.dimension() < 3;
  }

  // Appends to `missing` the absent images inside the spheres of the numbered tetrahedra among `cells`
  // (each image once, and only those not already inserted). False if a sphere is too large to search
  // (it reaches half the box).
  template <class Cells>
  bool find_missing(const Cells& cells, std::vector<PeriodicImage>& missing) {
    const double L = ghosts_.box(), w = ghosts_.width();
    // Slack for the floating-point circumcentre (error below ~1e-12 of the cell size: voronoi_delaunay.hpp).
    const double tol = 1e-9 * (L + w);
    struct Ball {
      Vec3 c;
      double reach;
    };
    std::vector<Ball> outside;
    double reach_max = 0;
    for (auto t : cells) {
      if (t->info().number == kNone) continue;
      const Vec3& c = t->info().centre;
      const double r = (to_vec(t->vertex(0)->point()) - c).norm();
      bool inside = true;
      for (int k = 0; k < 3; ++k) inside = inside && c[k] - r > -w + tol && c[k] + r < L + w - tol;
      if (inside) continue;
      outside.push_back({c, r * (1 + 1e-9) + tol});
      reach_max = std::max(reach_max, outside.back().reach);
    }
    if (outside.empty()) return true;
    if (!(reach_max < 0.5 * L)) return false;
    if (!search_) search_ = std::make_unique<PeriodicImageSearch>(x_, L, std::max(w, spacing_));
    std::unordered_set<std::uint64_t> queued;
    for (const Ball& b : outside) {
      const double reach2 = b.reach * b.reach;
      const bool ok = search_->for_each_image_near(b.c, b.reach, [&](const PeriodicImage& m, const Vec3& p) {
        if (m.is_real() || ghosts_.in_region(p) || (p - b.c).squaredNorm() > reach2) return;
        const std::uint64_t key = image_key(m);
        if (inserted_.count(key) || !queued.insert(key).second) return;
        missing.push_back(m);
      });
      if (!ok) return false;  // cannot happen: reach < L/2
    }
    for (const auto& m : missing) inserted_.insert(image_key(m));
    return true;
  }

  const Points& x_;
  std::size_t n_;
  PeriodicGhosts ghosts_;
  Delaunay dt_;
  std::vector<std::uint8_t> wanted_;  // by vertex info: the real points
  CellCounts cells_;
  double spacing_;
  std::unique_ptr<PeriodicImageSearch> search_;
  std::unordered_set<std::uint64_t> inserted_;  // fix-up images (outside the region)
  std::size_t fixups_ = 0;
};

}  // namespace

VoronoiCells voronoi_periodic_delaunay(const Points& x, double L, double width_factor) {
  const std::size_t n = x.size();
  if (n < 1) throw Error("voronoi: no points");
  if (n >= kNone / 64) throw Error("voronoi: too many points for 32-bit indices");
  if (!(width_factor > 0)) throw Error("voronoi: ghost width factor must be positive");
  double w = std::min(width_factor * std::cbrt(L * L * L / double(n)), 100 * L);
  for (int widenings = 0;; ++widenings) {
    Attempt attempt(x, L, w);
    if (attempt.certify()) {
      VoronoiCells out;
      attempt.fill(out);
      out.widenings = widenings;
      return out;
    }
    if (w >= 100 * L) throw Error("voronoi: the periodic ghost layer would exceed 100 box sides");
    w = std::min(2 * w, 100 * L);
  }
}

}  // namespace granpack
