// One Voronoi cell by clipping (internal to analyze/): the seed sits at the origin, every neighbour r adds the
// half-space of its bisector, 2 r.x <= |r|^2, and the cell is their intersection.
//
// Representation: the cell's boundary by its dual, a closed triangulated sphere whose vertices are the
// clipping planes and whose triangles are the cell's vertices (three planes each, counterclockwise seen from
// outside: det(r_a, r_b, r_c) > 0). A clip removes the triangles whose vertex lies beyond the new plane and
// fans the hole's boundary to it. twin_[x][y] is the triangle holding the directed edge x -> y, so the
// hole's boundary is found without walking it.
//
// Exactness: whether plane d cuts vertex (a, b, c) is whether d lies inside the circumsphere of the seed,
// a, b and c: the Delaunay in-sphere predicate. It is decided in floating point when the computed vertex is
// farther from the plane than a bound on its error, and otherwise by CGAL's exact predicate. Ties (lattices:
// cospherical neighbours) are broken by symbolic perturbation: plane k carries a power weight eps^k
// (earlier planes weigh more), so the cell is that of a power diagram in general position and every clip's
// hole is a disc. A cell is therefore always a valid polytope; its volume is continuous in the points, so
// a degenerate vertex split in two costs nothing but a zero-length edge.
#pragma once
#include <cstddef>
#include <array>
#include <cstdint>
#include <vector>

#include "geometry/vec3.hpp"

namespace granpack::voronoi_detail {

class ClippedCell {
 public:
  ClippedCell();
  // The cube |x|_inf <= half (six fake planes; half must exceed the cell, e.g. the box side L).
  void reset(double half);
  // Adds the bisector of r (r != 0). True when it cut the cell.
  bool clip(const Vec3& r);
  // An upper bound on the largest |vertex|: no neighbour with |r| > 2 radius() can cut the cell.
  double radius() const { return radius_; }
  // True while a face of the initial cube is still one of the cell's.
  bool unbounded() const;
  double volume() const;
  std::size_t vertices() const { return count_; }
  // The plane test four vertices at a time where the processor has AVX (the default), else two (SSE2), else
  // one: the same bits every way (tests compare them). False if the processor cannot.
  bool use_four_lanes(bool on);
  // Since reset(): plane tests and vertices that needed exact arithmetic.
  std::size_t exact_tests() const { return exact_tests_; }
  std::size_t exact_vertices() const { return exact_vertices_; }

 private:
  static constexpr std::size_t kMaxVertices = 65536;     // vertex ids are 16-bit
  static constexpr std::size_t kMaxPlaneTable = 4096;    // twin_ then holds 2^24 ids (32 MiB)

  struct Plane {
    Vec3 r;
    double r2, norm, r1;  // |r|^2, |r| and |r|_1, for the vertices and the filter
  };
  bool cuts_exactly(std::size_t t, std::uint16_t d) const;
  int classify(const Vec3& r, double r2, double r1);
  int classify_avx(const Vec3& r, double r2, double r1);
  void add_vertex(std::uint16_t a, std::uint16_t b, std::uint16_t c, std::size_t slot);
  void move_vertex(std::size_t from, std::size_t to);
  void set_twins(std::size_t t);
  void compact_planes();
  void grow_vertices();
  void update_radius();

  std::vector<Plane> planes_;
  // Triangles (cell vertices), structure of arrays padded to a multiple of four (the plane test runs two or
  // four at a time; a padding vertex at the origin is never cut): the plane ids, the vertex, its error bound.
  // Capacities grow (rarely: a cell of F faces has at most 2F - 4 vertices, and planes that no longer
  // bound the cell are dropped before the plane table grows).
  std::size_t count_ = 0, capacity_ = 0, plane_capacity_ = 0;
  bool four_lanes_ = false;  // set by the constructor where the processor has AVX
  std::vector<double> vx_, vy_, vz_;
  std::vector<double> err_;  // bound on the plane test's dot-product error per unit |r|_1
  std::vector<double> v2_;   // |v|^2, for the radius
  std::vector<std::array<std::uint16_t, 3>> tri_;
  std::vector<std::uint8_t> state_;  // during a clip: 0 kept, 1 cut, 2 undecided
  std::vector<std::uint16_t> twin_;  // twin_[x * plane_capacity_ + y]: the triangle holding x -> y
  std::vector<std::uint32_t> cut_, hole_;
  double radius_ = 0, half_ = 0;
  mutable std::size_t exact_tests_ = 0;
  std::size_t exact_vertices_ = 0;
};

}  // namespace granpack::voronoi_detail
