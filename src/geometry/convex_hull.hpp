// Distances to the boundary of a bounded sample. A measured packing is cut by its container; grains near the
// cut have meaningless Voronoi cells and truncated neighbourhoods. The sample's extent is taken to be the
// convex hull of its centres, and a grain counts as interior when its centre lies at least a margin inside it.
#pragma once
#include <vector>

#include "geometry/vec3.hpp"

namespace granpack {

// For each point, the distance from it to the boundary of the convex hull of all points (0 for points on the
// hull). Throws Error if the points span no volume (fewer than 4 or all coplanar).
std::vector<double> distance_to_hull(const Points& x);

// Points whose distance_to_hull >= margin.
std::vector<bool> interior_mask(const Points& x, double margin);

}  // namespace granpack
