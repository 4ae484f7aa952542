// Voronoi cells of sphere centres: the volume of every grain's cell, exactly where other methods fail.
//
// Engine: one non-periodic CGAL Delaunay triangulation (filtered exact predicates, Epick) decides the
// combinatorics; each cell's volume is a sum over its Delaunay facets of small pyramids built from the
// circumcentres of the two tetrahedra on either side (voronoi_delaunay.hpp). Periodic packings get the
// exact periodic tessellation through a certified ghost layer (voronoi_periodic.cpp): the triangulation is
// built over the real points and their images within a layer of width w, and it is accepted only when no
// periodic image that is missing from it lies inside the circumsphere of any tetrahedron touching a real
// point; missing images found inside are inserted, and w is doubled when a sphere is too large to search.
//
// Why this engine: voro++'s fixed tolerance gets cells of jittered lattices wrong, CGAL's periodic
// triangulation is three times slower to build, and a hand-written triangulation was not fast enough to
// trade CGAL's tested code for (measurements: docs/decisions.md, "Voronoi volumes").
#pragma once
#include <cstdint>
#include <vector>

#include "geometry/vec3.hpp"

namespace granpack {

struct VoronoiCells {
  std::vector<double> volume;          // per grain, d^3; NaN where the grain has no cell
  std::vector<std::uint8_t> has_cell;  // 1 where volume is defined
  double min_distance = 0;             // closest pair of grains (periodic images included), d
  // How the engine got there (deterministic, but engine details: reported, not stored).
  std::size_t ghosts = 0;               // periodic images in the triangulation, ghost layer and fix-ups
  std::size_t fixup_images = 0;         // of which inserted by the certification (outside the layer)
  double ghost_width = 0;               // final layer width w, d
  int widenings = 0;                    // times w was doubled
  std::size_t exact_circumcentres = 0;  // tetrahedra too flat for floating point: circumcentre in exact rationals
  std::size_t tetrahedra = 0;           // finite tetrahedra in the triangulation
};

// The periodic Voronoi tessellation of points in [0, L)^3 (no duplicates; validate_packing checks):
// every grain has a cell and the volumes sum to L^3 up to round-off. width_factor: the initial ghost layer
// width in mean spacings (L^3/N)^(1/3); it changes the speed, never the result.
constexpr double kGhostWidthFactor = 1.5;
VoronoiCells voronoi_periodic(const Points& x, double L, double width_factor = kGhostWidthFactor);

// A bounded sample: the Voronoi cells of the grains with wanted[i], among all the sample's points. Grains on
// the convex hull (unbounded cells) get none even if wanted. Callers choose wanted by the margin rule
// (geometry/convex_hull.hpp: interior_mask).
VoronoiCells voronoi_bounded(const Points& x, const std::vector<bool>& wanted);

}  // namespace granpack
