// The Voronoi result file, V.h5, written by `granpack voronoi` and read by the workflow and tests.
//
// HDF5 schema (format "granpack-voronoi", version 1; see docs/formats.md):
//   /                   attrs format, format_version, granpack_version, n, boundary ("periodic"|"bounded"), units
//   /volumes            float64 [n], d^3: each grain's Voronoi volume, NaN for flagged grains (no cell)
//   /interior           uint8 [n]: 1 where the grain has a cell (periodic: all; bounded: the margin rule)
//   /summary            attrs: the numbers of analyze/voronoi_summary.hpp (NaN where undefined)
//   /provenance         attrs: analysis = "voronoi", granpack_version, margin (bounded), inputs ("path sha256")
//   /provenance/input   attrs: the input packing's own provenance, copied
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "io/attributes.hpp"

namespace granpack {

struct VoronoiFile {
  std::string boundary;               // "periodic" | "bounded"
  std::vector<double> volumes;        // d^3, NaN where no cell
  std::vector<std::uint8_t> interior;  // 1 where the grain has a cell
  Attributes summary, provenance, input_provenance;
};

void write_voronoi(const std::string& path, const VoronoiFile& f);  // atomic, byte-reproducible
VoronoiFile read_voronoi(const std::string& path);                 // throws Error naming the file

}  // namespace granpack
