// The common-neighbour result file, C.h5, written by `granpack cna` and read by the workflow.
//
// HDF5 schema (format "granpack-cna", version 1; see docs/formats.md):
//   /                       attrs format, format_version, granpack_version, boundary, grains, counted_grains,
//                           min_distance (d), units
//   /cutoffs                float64 [m], the cutoffs in the order asked (d)
//   /cutoff_<c>             one group per cutoff, <c> the shortest decimal that reads back as the cutoff;
//                           attrs cutoff (d), pairs, mean_neighbours, delta (NaN when undefined), qmax
//   /cutoff_<c>/q_counts    int64 [qmax + 1]: pairs with q = 0 .. qmax common neighbours
//   /provenance             attrs analysis = "cna", granpack_version, cutoffs, margin (bounded only),
//                           inputs ("path sha256"), input_generator
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "io/attributes.hpp"

namespace granpack {

struct CnaFileCutoff {
  double cutoff = 0;                   // d
  std::int64_t pairs = 0;
  double mean_neighbours = 0;
  double delta = 0;                    // NaN when undefined
  std::vector<std::int64_t> q_counts;  // pairs with q = 0 .. qmax common neighbours
};

struct CnaFile {
  std::string boundary;  // "periodic" | "bounded"
  std::size_t grains = 0, counted_grains = 0;
  double min_distance = 0;  // d
  std::vector<CnaFileCutoff> cutoffs;
  Attributes provenance;
};

void write_cna(const std::string& path, const CnaFile& f);  // atomic, byte-reproducible

}  // namespace granpack
