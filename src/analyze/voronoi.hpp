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
// Why this engine. Measured here (2 shared cores, load average 8-11, CPU seconds, 1e5 Poisson points):
//   - voro++ 0.4.6 (Debian) is fast (its command line: 1.35 s including text I/O) but decides cell topology
//     with a fixed 1e-11 tolerance: on a 4000-grain FCC crystal jittered by 1e-12..1e-10 d it gets 3-21
//     cells wrong and drops up to 2 (test_analyze_voronoi_lattices).
//   - CGAL's Periodic_3_Delaunay_triangulation_3 takes 3.19 s to construct alone, against 0.98 s for the
//     non-periodic triangulation of the same points: rejected.
//   - Non-periodic CGAL triangulation by insertion order: spatially sorted range insertion 0.96 s; input
//     order with the last vertex as hint 4.67 s; Fast_location hierarchy 2.55 s, sorted 1.04 s. So: sorted.
//   - A flat-array Bowyer-Watson with the same filtered predicates and perturbation (a prototype) built the
//     triangulation in 0.645 s against CGAL's 0.747 s: 1.16x, too little to trade CGAL's tested code for.
// The triangulation is about 60% of the engine's time and the volume sum ~10%. The first touch of the
// triangulation's memory cost another ~15% in page faults until its containers took their memory from
// 32 MiB huge-page chunks (util/huge_arena.hpp: 27000 faults -> 5600 at 1e5 points, 15-18% less CPU time
// in interleaved runs). bench_voronoi.sh records the end-to-end rates next to voro++'s.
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
