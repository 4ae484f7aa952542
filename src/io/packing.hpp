// A packing of equal spheres as every stage sees it: centres in units of the sphere diameter (d = 1), in a
// periodic cube of side L (centres in [0, L)) or in a bounded sample, with the provenance of how it was made
// and the summary its maker computed.
//
// HDF5 schema (format "granpack-packing", version 1; see docs/formats.md):
//   /                 attrs format, format_version, granpack_version, n, boundary ("periodic"|"bounded"),
//                     box_side (periodic only, d), diameter (=1), units
//   /positions        float64 [n][3], attr units = "d"
//   /provenance       attrs generator, seed, every parameter, inputs ("path sha256" per line)
//   /summary          attrs the maker's results (packing_fraction, ...)
#pragma once
#include <optional>
#include <string>

#include "geometry/vec3.hpp"
#include "io/attributes.hpp"

namespace granpack {

// Limits every packing respects, so that differences, squared distances and box volumes are representable
// doubles (beyond them a search cannot order pairs): |coordinate| <= kMaxCoordinate, periodic side in
// [kMinBoxSide, kMaxBoxSide], all in d.
constexpr double kMaxCoordinate = 1e50;
constexpr double kMinBoxSide = 1e-50;
constexpr double kMaxBoxSide = 1e50;

struct Packing {
  Points positions;           // sphere centres, d = 1
  std::optional<double> box;  // periodic cube side (d); nullopt for a bounded sample
  Attributes provenance;      // generator, parameters, seed, inputs
  Attributes summary;         // results of the generator

  std::size_t size() const { return positions.size(); }
  bool periodic() const { return box.has_value(); }
  // N (pi/6) / L^3 for a periodic packing; NaN for a bounded one (its fraction is local, from Voronoi cells).
  double packing_fraction() const;
};

// Checks what every analysis and writer relies on, throwing a one-line Error (prefixed with `what`):
// at least `min_points` points, all finite and within the limits above, inside [0, L) when periodic, no two closer than 1e-12 L
// (periodic images included; L is the bounding-box side when bounded). Returns the closest pair distance.
double validate_packing(const Packing& p, const std::string& what, std::size_t min_points = 2);

// The default provenance every maker starts from: granpack_version and generator.
Attributes base_provenance(const std::string& generator);

void write_packing(const std::string& path, const Packing& p);  // atomic, byte-reproducible
Packing read_packing(const std::string& path);                   // validates

}  // namespace granpack
