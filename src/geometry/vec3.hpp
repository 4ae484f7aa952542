// Points and displacements are Eigen 3-vectors: contiguous (3 doubles, no padding), so a std::vector<Vec3>
// is the N x 3 float64 array that HDF5 stores.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <vector>

namespace granpack {
using Vec3 = Eigen::Vector3d;
using Points = std::vector<Vec3>;
}  // namespace granpack
