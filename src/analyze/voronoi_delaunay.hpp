// The Delaunay side of the Voronoi engine, shared by the periodic and bounded drivers (internal to analyze/).
//
// Combinatorics: CGAL's Delaunay_triangulation_3 over Epick, whose filtered predicates are exact, with
// symbolic perturbation for cospherical points (exact lattices): the triangulation is a valid Delaunay
// triangulation of the input doubles, whatever their degeneracy.
//
// Geometry: a grain's Voronoi cell is the union of pyramids from the grain over its faces; the face dual to
// Delaunay edge (a, b) is the polygon of the circumcentres of the tetrahedra around the edge, in the bisector
// plane, at height |b - a|/2 from both a and b. Fanning each face from the edge midpoint m gives one signed
// pyramid per Delaunay facet (a, b, x) and edge of it: det(b - a, c' - m, c - m) / 12, with c, c' the
// circumcentres of the facet's two tetrahedra in the order that turns counterclockwise around b - a, and it
// counts for both a and b. Signed terms are exact whether or not m lies inside the face (non-Gabriel edges),
// and a degenerate face (cospherical tetrahedra sharing a circumcentre) contributes zero, as it should.
// Every difference is taken between nearby points, so relative accuracy is set by the cell size, not by the
// coordinates' magnitude.
//
// Circumcentres are computed in floating point relative to a vertex when the tetrahedron is well shaped and
// in exact rationals (then rounded) when it is flat: the floating-point error grows like
// |a||b||c| / det(a, b, c) (edges a, b, c from one vertex), which is unbounded for the slivers that jittered
// lattices produce; above kFlatness we switch.
#pragma once
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <cstdint>
#include <limits>
#include <vector>

#include "geometry/vec3.hpp"
#include "util/huge_arena.hpp"

namespace granpack::voronoi_detail {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

// What a tetrahedron carries: its circumcentre, kept in the cell itself because the volume sum reads it
// from the neighbour it is already visiting (a separate array would cost a second cache miss per facet),
// and its number, which orders each facet's two cells so that a facet is counted once, reproducibly.
// (Tetrahedra made by later insertions are renumbered by number_new_cells, whatever CGAL left in them.)
struct CellData {
  Vec3 centre;
  std::uint32_t number = kNone;  // kNone: touches no wanted vertex, or infinite
};

// CGAL's cell and vertex bases under names of our own, so that std::allocator can be specialised for them
// (below): the triangulation's containers then take their memory from the huge-page arena.
template <class Base>
struct ArenaCell : Base {
  using Base::Base;
  template <class Tds2>
  struct Rebind_TDS {
    using Other = ArenaCell<typename Base::template Rebind_TDS<Tds2>::Other>;
  };
};
template <class Base>
struct ArenaVertex : Base {
  using Base::Base;
  template <class Tds2>
  struct Rebind_TDS {
    using Other = ArenaVertex<typename Base::template Rebind_TDS<Tds2>::Other>;
  };
};

using Vb = ArenaVertex<CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, K>>;  // info: point index
using Cb = ArenaCell<CGAL::Triangulation_cell_base_with_info_3<CellData, K, CGAL::Delaunay_triangulation_cell_base_3<K>>>;

// |a||b||c| / det(a, b, c) above which a circumcentre is computed exactly. A regular tetrahedron has sqrt 2;
// at 1e3 the floating-point error is below ~1e-12 of the edge length (a few ulps times the ratio).
constexpr double kFlatness = 1e3;

}  // namespace granpack::voronoi_detail

// The allocators of the triangulation's cell and vertex containers (CGAL's Compact_container uses
// std::allocator): the huge-page arena (util/huge_arena.hpp). Specialising std::allocator is allowed for
// program-defined types; voronoi_delaunay.cpp checks that the containers pick these up.
namespace std {
template <class B>
struct allocator<granpack::voronoi_detail::ArenaCell<B>> : granpack::HugeArenaAllocator<granpack::voronoi_detail::ArenaCell<B>> {
  allocator() = default;
  template <class U>
  allocator(const allocator<U>&) {}
};
template <class B>
struct allocator<granpack::voronoi_detail::ArenaVertex<B>>
    : granpack::HugeArenaAllocator<granpack::voronoi_detail::ArenaVertex<B>> {
  allocator() = default;
  template <class U>
  allocator(const allocator<U>&) {}
};
}  // namespace std

namespace granpack::voronoi_detail {

using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using Delaunay = CGAL::Delaunay_triangulation_3<K, Tds>;

inline Vec3 to_vec(const Point& p) { return {p.x(), p.y(), p.z()}; }

// Inserts points[i] with vertex info i, in CGAL's spatial order (BRIO Hilbert sort: each point near the
// previous one, so that locating it is a short walk), reporting progress on a terminal.
void insert_sorted(Delaunay& dt, const std::vector<Point>& points);

// The circumcentre of four non-coplanar points in exact rationals, rounded to doubles.
Vec3 exact_circumcentre(const Point& p0, const Point& p1, const Point& p2, const Point& p3);

// The circumcentre of a positively oriented tetrahedron; `exact` is set when rationals were needed.
Vec3 circumcentre(const Point& p0, const Point& p1, const Point& p2, const Point& p3, bool& exact);

struct CellCounts {
  std::uint32_t numbered = 0;  // tetrahedra numbered so far (the next number)
  std::size_t exact = 0;       // circumcentres that needed exact arithmetic
  std::size_t finite = 0;      // finite tetrahedra when number_cells ran
};

// wanted[info] says which vertices need their cell. Numbers the finite tetrahedra touching a wanted vertex
// and computes their circumcentres; every other cell (infinite ones included) gets number kNone.
CellCounts number_cells(Delaunay& dt, const std::vector<std::uint8_t>& wanted);

// After inserting new_vertices: numbers the tetrahedra around them, which are all the tetrahedra created
// since number_cells (the others kept their numbers and centres). Returns the newly numbered ones.
std::vector<Delaunay::Cell_handle> number_new_cells(Delaunay& dt,
                                                    const std::vector<Delaunay::Vertex_handle>& new_vertices,
                                                    const std::vector<std::uint8_t>& wanted, CellCounts& counts);

// Adds the Voronoi volume of every wanted vertex to volume[info] (volume zeroed by the caller, and as long
// as the largest wanted info); cells numbered as above, and no wanted vertex on the convex hull. Returns
// the squared length of the shortest Delaunay edge with a wanted end.
double accumulate_volumes(const Delaunay& dt, const std::vector<std::uint8_t>& wanted, std::vector<double>& volume);

}  // namespace granpack::voronoi_detail
