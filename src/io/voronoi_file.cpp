#include "io/voronoi_file.hpp"

#include "granpack/version.hpp"
#include "io/hdf5_file.hpp"
#include "util/error.hpp"

namespace granpack {

void write_voronoi(const std::string& path, const VoronoiFile& f) {
  if (f.interior.size() != f.volumes.size()) throw Error("write_voronoi: /interior and /volumes differ in size");
  H5Writer w(path);
  Attributes root;
  root.set("format", "granpack-voronoi");
  root.set("format_version", 1);
  root.set("granpack_version", std::string(kVersion));
  root.set("n", static_cast<long long>(f.volumes.size()));
  root.set("boundary", f.boundary);
  root.set("units", "volumes in d^3 (sphere diameter d = 1)");
  w.attributes("/", root);
  w.dataset("/volumes", f.volumes, {hsize_t(f.volumes.size())}, "d^3");
  w.dataset("/interior", f.interior, "1 = the grain has a Voronoi cell");
  w.attributes("/summary", f.summary);
  w.attributes("/provenance", f.provenance);
  w.attributes("/provenance/input", f.input_provenance);
  w.commit();
}

VoronoiFile read_voronoi(const std::string& path) {
  H5Reader r(path);
  const Attributes root = r.attributes("/");
  check_format(root, path, "granpack-voronoi", "granpack Voronoi file", 1);
  VoronoiFile f;
  f.boundary = root.get_string("boundary");
  std::vector<hsize_t> dims;
  f.volumes = r.doubles("/volumes", dims);
  f.interior = r.bytes("/interior");
  if (dims.size() != 1 || f.interior.size() != f.volumes.size() || root.get_double("n") != double(f.volumes.size()))
    throw Error("'" + path + "': /volumes, /interior and n disagree (truncated?)");
  f.summary = r.attributes("/summary");
  f.provenance = r.attributes("/provenance");
  f.input_provenance = r.attributes("/provenance/input");
  return f;
}

}  // namespace granpack
