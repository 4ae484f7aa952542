#include "io/packing.hpp"

#include <cmath>
#include <limits>

#include "geometry/cell_grid.hpp"
#include "granpack/version.hpp"
#include "io/hdf5_file.hpp"
#include "util/error.hpp"
#include "util/huge_pages.hpp"
#include "util/json.hpp"

namespace granpack {

double Packing::packing_fraction() const {
  if (!box) return std::numeric_limits<double>::quiet_NaN();
  return double(size()) * (M_PI / 6.0) / (*box * *box * *box);
}

Attributes base_provenance(const std::string& generator) {
  Attributes a;
  a.set("generator", generator);
  a.set("granpack_version", std::string(kVersion));
  return a;
}

double validate_packing(const Packing& p, const std::string& what, std::size_t min_points) {
  if (p.size() < min_points)
    throw Error(what + ": " + std::to_string(p.size()) + " point(s); at least " + std::to_string(min_points) +
                " needed");
  if (p.box && !(std::isfinite(*p.box) && *p.box > 0)) throw Error(what + ": box side must be positive and finite");
  if (p.box && !(*p.box >= kMinBoxSide && *p.box <= kMaxBoxSide))
    throw Error(what + ": box side " + format_double(*p.box) + " d is outside [1e-50, 1e50] d (limits that keep "
                "distances and volumes representable)");
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec3& x = p.positions[i];
    if (!x.allFinite()) throw Error(what + ": point " + std::to_string(i) + " is not finite (NaN or inf)");
    if (x.cwiseAbs().maxCoeff() > kMaxCoordinate)
      throw Error(what + ": point " + std::to_string(i) + " has a coordinate beyond 1e50 d in magnitude (the limit "
                  "that keeps squared distances representable)");
    if (p.box)
      for (int k = 0; k < 3; ++k)
        if (x[k] < 0 || x[k] >= *p.box)
          throw Error(what + ": point " + std::to_string(i) + " lies outside the periodic box [0, " +
                      format_double(*p.box) + ")");
  }
  double scale;
  if (p.box) {
    scale = *p.box;
  } else {
    Vec3 lo = p.positions[0], hi = p.positions[0];
    for (const auto& x : p.positions) {
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    }
    scale = (hi - lo).maxCoeff();
  }
  const ClosestPair c = closest_pair(p.positions, p.box);
  if (c.distance < 1e-12 * scale)
    throw Error(what + ": points " + std::to_string(c.i) + " and " + std::to_string(c.j) + " are duplicates" +
                (p.box ? " (periodic images included)" : "") + ", distance " + format_double(c.distance));
  return c.distance;
}

void write_packing(const std::string& path, const Packing& p) {
  validate_packing(p, "refusing to write '" + path + "'", 1);
  H5Writer w(path);
  Attributes root;
  root.set("format", "granpack-packing");
  root.set("format_version", 1);
  root.set("granpack_version", std::string(kVersion));
  root.set("n", static_cast<long long>(p.size()));
  root.set("boundary", p.box ? "periodic" : "bounded");
  if (p.box) root.set("box_side", *p.box);
  root.set("diameter", 1.0);
  root.set("units", "lengths in sphere diameters (d = 1)");
  w.attributes("/", root);
  std::vector<double> flat(3 * p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int k = 0; k < 3; ++k) flat[3 * i + k] = p.positions[i][k];
  w.dataset("/positions", flat, {hsize_t(p.size()), 3}, "d");
  w.attributes("/provenance", p.provenance);
  w.attributes("/summary", p.summary);
  w.commit();
}

Packing read_packing(const std::string& path) {
  H5Reader r(path);
  const Attributes root = r.attributes("/");
  check_format(root, path, "granpack-packing", "granpack packing", 1);
  Packing p;
  const AttrValue* b = root.find("boundary");
  const std::string boundary = b && std::holds_alternative<std::string>(*b) ? std::get<std::string>(*b) : "";
  if (boundary == "periodic") {
    const AttrValue* side = root.find("box_side");
    if (!side || !std::holds_alternative<double>(*side))
      throw Error("'" + path + "': a periodic packing needs a float box_side attribute");
    p.box = std::get<double>(*side);
  } else if (boundary != "bounded") {
    throw Error("'" + path + "': boundary must be 'periodic' or 'bounded'");
  }
  std::vector<hsize_t> dims;
  const std::vector<double> flat = r.doubles("/positions", dims);
  if (dims.size() != 2 || dims[1] != 3) throw Error("'" + path + "': /positions must be n x 3");
  if (root.has("n") && !(std::holds_alternative<std::int64_t>(*root.find("n")) &&
                         std::get<std::int64_t>(*root.find("n")) == std::int64_t(dims[0])))
    throw Error("'" + path + "': attribute n disagrees with /positions (truncated?)");
  reserve_huge(p.positions, dims[0]);
  p.positions.resize(dims[0]);
  for (std::size_t i = 0; i < dims[0]; ++i) p.positions[i] = Vec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
  if (r.has("/provenance")) p.provenance = r.attributes("/provenance");
  if (r.has("/summary")) p.summary = r.attributes("/summary");
  validate_packing(p, "'" + path + "'");
  return p;
}

}  // namespace granpack
