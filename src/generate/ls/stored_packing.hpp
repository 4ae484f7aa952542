// The last two steps of the LS protocol, which no longer need the engine: the final state stored at d = 1
// (rescale) and the numbers and provenance that go with it (describe).
#pragma once
#include <vector>

#include "generate/ls.hpp"
#include "geometry/vec3.hpp"

namespace granpack::ls {

// The packing at d = 1 from the positions in the unit box (`unit`, in [0, 1)) of spheres of diameter `sigma`
// whose closest centres are `closest` apart: if round-off left any pair closer than sigma, the diameter is
// shrunk to `closest` first (st.overlap_removed; more than 1e-9 is refused as a defect). Sets
// st.overlap_removed, st.min_distance and st.packing_fraction.
Packing rescale_to_unit_diameter(const std::vector<Vec3>& unit, double sigma, double closest, LsStatistics& st);

// The contact network's numbers (st.mean_contacts, backbone_*) and the packing's /provenance and /summary.
void describe(const LsParameters& p, LsStatistics& st, Packing& packing);

}  // namespace granpack::ls
