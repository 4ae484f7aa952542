// The common-neighbour results as the outside world reads them: the --json object and the C.h5 file.
//
// C.h5 (format "granpack-cna", version 1; see docs/formats.md):
//   /                       attrs format, format_version, granpack_version, boundary, grains, counted_grains,
//                           min_distance (d), units
//   /cutoffs                float64 [m], the cutoffs in the order asked (d)
//   /cutoff_<c>             one group per cutoff, <c> the shortest decimal that reads back as the cutoff;
//                           attrs cutoff (d), pairs, mean_neighbours, delta (NaN when undefined), qmax
//   /cutoff_<c>/q_counts    int64 [qmax + 1]: pairs with q = 0 .. qmax common neighbours
//   /provenance             attrs analysis = "cna", granpack_version, cutoffs, margin (bounded only),
//                           inputs ("path sha256"), input_generator
#pragma once
#include <string>

#include "analyze/cna.hpp"
#include "io/attributes.hpp"
#include "util/json.hpp"

namespace granpack {

// The shortest decimal (%.Ng, N <= 17) that parses back to exactly x: "1.255", not "1.2549999999999999".
std::string shortest_decimal(double x);

// One cutoff as a JSON object: cutoff pairs p delta mean_neighbours min_distance grains counted_grains.
// p maps each q present (as a string) to its fraction of the pairs.
Json cna_json(const CnaCutoff& c, const CnaResult& r);

// Writes C.h5 atomically and byte-reproducibly; provenance goes to /provenance as given.
void write_cna(const std::string& path, const CnaResult& r, const Attributes& provenance);

}  // namespace granpack
