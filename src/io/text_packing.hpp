// Packings as whitespace-separated text: the way experimental samples arrive (and leave). Import checks every
// line and rescales to d = 1; export writes 17 significant digits, so import(export(p)) == p exactly.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "io/packing.hpp"

namespace granpack {

struct TextImportOptions {
  std::optional<double> periodic_side;  // L in the file's units; nullopt = bounded
  double diameter = 1.0;                // sphere diameter in the file's units
  std::vector<std::string> columns;     // e.g. {"id","x","y","z","r"}; empty: 3 = x y z, 4 = index x y z
  bool wrap = false;                    // wrap periodic points into [0, L) instead of rejecting them
};

// Reads and validates (duplicates, NaN, outside the box, too few points); provenance names the file and its
// sha256. Throws Error with the file name and line number.
Packing import_text(const std::string& path, const TextImportOptions& options);

// "#" header (n, box or bounded, units, provenance), then "x y z" per grain.
std::string export_text(const Packing& p);

// A path as it should be stored: relative (to the working directory, i.e. the repository root for the
// workflow), never absolute.
std::string storable_path(const std::string& path);

}  // namespace granpack
