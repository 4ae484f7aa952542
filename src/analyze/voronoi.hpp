// Voronoi cells of sphere centres: the volume of every grain's cell, exactly where other methods fail.
//
// Two engines, both deciding combinatorics with CGAL's exact predicates (filtered, Epick) and breaking ties
// by symbolic perturbation, so that exact lattices and their jittered copies get correct cells:
//   - periodic packings, cell by cell (voronoi_periodic_clip.cpp, voronoi_cell.hpp): each cell is its
//     grain's neighbours' bisectors clipped one by one, the in-sphere predicate deciding every cut that
//     floating point cannot; no global structure, so the memory is the input's;
//   - bounded samples, and the periodic engine's independent check: one non-periodic CGAL Delaunay
//     triangulation, each cell's volume a sum over its Delaunay facets of pyramids built from circumcentres
//     (voronoi_delaunay.hpp); periodic packings through a certified ghost layer (the triangulation holds
//     the real points and their images within a layer of width w, and is accepted only when no missing
//     periodic image lies inside the circumsphere of a tetrahedron touching a real point).
//
// Why these: voro++'s fixed tolerance gets cells of jittered lattices wrong, CGAL's periodic triangulation
// is three times slower to build, and clipping does less than a triangulation of the points plus their
// ghosts (measurements: docs/decisions.md, "Voronoi volumes").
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
  std::size_t exact_circumcentres = 0;  // cell vertices (circumcentres) too flat for floating point: exact rationals
  std::size_t tetrahedra = 0;           // Delaunay engine: finite tetrahedra in the triangulation
  std::size_t exact_tests = 0;          // clipping engine: cuts decided by the exact predicate
  std::size_t cell_vertices = 0;        // clipping engine: vertices summed over the cells
};

// The periodic Voronoi tessellation of points in [0, L)^3 (no duplicates; validate_packing checks, and
// the engine refuses them): every grain has a cell and the volumes sum to L^3 up to round-off.
VoronoiCells voronoi_periodic(const Points& x, double L);

// The same tessellation from the Delaunay engine, kept as the independent check of the one above (tests,
// benchmarks). width_factor: the initial ghost layer width in mean spacings (L^3/N)^(1/3); it changes the
// speed, never the result.
constexpr double kGhostWidthFactor = 1.5;
VoronoiCells voronoi_periodic_delaunay(const Points& x, double L, double width_factor = kGhostWidthFactor);

// A bounded sample: the Voronoi cells of the grains with wanted[i], among all the sample's points. Grains on
// the convex hull (unbounded cells) get none even if wanted. Callers choose wanted by the margin rule
// (geometry/convex_hull.hpp: interior_mask).
VoronoiCells voronoi_bounded(const Points& x, const std::vector<bool>& wanted);

}  // namespace granpack
