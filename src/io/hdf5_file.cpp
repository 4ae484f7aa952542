#include "io/hdf5_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "util/error.hpp"
#include "util/huge_pages.hpp"
#include "util/json.hpp"

namespace granpack {
namespace {

// Closes an hid_t at scope exit with the right H5*close.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

hid_t object_plist(hid_t cls) {
  hid_t p = H5Pcreate(cls);
  H5Pset_obj_track_times(p, 0);
  if (cls != H5P_DATASET_CREATE) H5Pset_attr_creation_order(p, H5P_CRT_ORDER_TRACKED);
  return p;
}

void write_attribute(hid_t obj, const std::string& key, const AttrValue& value, const std::string& where) {
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  hid_t type;
  Handle owned{-1, H5Tclose};
  const void* data;
  std::string s;
  std::int64_t i;
  double d;
  if (auto pd = std::get_if<double>(&value)) {
    d = *pd;
    type = H5T_IEEE_F64LE;
    data = &d;
  } else if (auto pi = std::get_if<std::int64_t>(&value)) {
    i = *pi;
    type = H5T_STD_I64LE;
    data = &i;
  } else {
    s = std::get<std::string>(value);
    owned.id = H5Tcopy(H5T_C_S1);
    H5Tset_size(owned.id, std::max<std::size_t>(s.size(), 1));
    H5Tset_strpad(owned.id, H5T_STR_NULLPAD);
    type = owned.id;
    if (s.empty()) s.push_back('\0');
    data = s.data();
  }
  Handle attr{H5Acreate2(obj, key.c_str(), type, space.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (attr.id < 0 || H5Awrite(attr.id, type, data) < 0) throw Error("cannot write attribute '" + key + "' in " + where);
}

// Reads one attribute into out. Only scalar numbers and strings belong to the schema: anything else (arrays,
// compound types, ...), as foreign files carry, is skipped, so that the format check can say what the file is.
// Every string kind h5py writes is read: fixed or variable length, ASCII or UTF-8, any padding.
herr_t collect_attr(hid_t obj, const char* name, const H5A_info_t*, void* op) {
  auto* out = static_cast<Attributes*>(op);
  Handle attr{H5Aopen(obj, name, H5P_DEFAULT), H5Aclose};
  if (attr.id < 0) return -1;
  Handle space{H5Aget_space(attr.id), H5Sclose};
  if (space.id < 0) return -1;
  const H5S_class_t shape = H5Sget_simple_extent_type(space.id);
  if (!(shape == H5S_SCALAR || (shape == H5S_SIMPLE && H5Sget_simple_extent_npoints(space.id) == 1))) return 0;
  Handle type{H5Aget_type(attr.id), H5Tclose};
  const H5T_class_t cls = H5Tget_class(type.id);
  if (cls == H5T_FLOAT) {
    double d;
    if (H5Aread(attr.id, H5T_NATIVE_DOUBLE, &d) < 0) return -1;
    out->set(name, d);
  } else if (cls == H5T_INTEGER) {
    if (H5Tget_sign(type.id) == H5T_SGN_NONE && H5Tget_size(type.id) >= 8) {
      unsigned long long u;
      if (H5Aread(attr.id, H5T_NATIVE_ULLONG, &u) < 0) return -1;
      if (u > 0x7fffffffffffffffULL) out->set(name, double(u));
      else out->set(name, AttrValue(std::int64_t(u)));
    } else {
      long long i;
      if (H5Aread(attr.id, H5T_NATIVE_LLONG, &i) < 0) return -1;
      out->set(name, AttrValue(std::int64_t(i)));
    }
  } else if (cls == H5T_STRING) {
    Handle mem{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_cset(mem.id, H5Tget_cset(type.id));  // ASCII or UTF-8 as stored: no conversion between them
    if (H5Tis_variable_str(type.id) > 0) {
      char* s = nullptr;
      H5Tset_size(mem.id, H5T_VARIABLE);
      if (H5Aread(attr.id, mem.id, &s) < 0) return -1;
      out->set(name, AttrValue(std::string(s ? s : "")));
      H5free_memory(s);
    } else {
      const std::size_t n = H5Tget_size(type.id);
      if (n == 0 || n > (1u << 20)) return 0;  // not a schema string
      H5Tset_size(mem.id, n + 1);
      H5Tset_strpad(mem.id, H5T_STR_NULLTERM);
      std::string s(n + 1, '\0');
      if (H5Aread(attr.id, mem.id, s.data()) < 0) return -1;
      s.resize(std::strlen(s.c_str()));
      if (H5Tget_strpad(type.id) == H5T_STR_SPACEPAD)
        while (!s.empty() && s.back() == ' ') s.pop_back();
      out->set(name, AttrValue(s));
    }
  }
  return 0;
}

}  // namespace

void hdf5_quiet() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

void check_format(const Attributes& root, const std::string& path, const std::string& format,
                  const std::string& what, std::int64_t version) {
  const AttrValue* f = root.find("format");
  if (!f || !std::holds_alternative<std::string>(*f) || std::get<std::string>(*f) != format)
    throw Error("'" + path + "' is not a " + what + " (no format = " + format + ")");
  const AttrValue* v = root.find("format_version");
  if (!v || !std::holds_alternative<std::int64_t>(*v))
    throw Error("'" + path + "': format_version is missing or not an integer");
  if (std::get<std::int64_t>(*v) != version)
    throw Error("'" + path + "': format_version " + std::to_string(std::get<std::int64_t>(*v)) +
                " is not supported (this granpack reads version " + std::to_string(version) + ")");
}

H5Writer::H5Writer(const std::string& path) : out_(path, AtomicOutput::Mode::NameOnly) {
  hdf5_quiet();
  Handle fcpl{object_plist(H5P_FILE_CREATE), H5Pclose};
  Handle fapl{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
  H5Pset_libver_bounds(fapl.id, H5F_LIBVER_V18, H5F_LIBVER_V18);
  // EXCL: created with O_EXCL on a name no one can predict, so no planted link is followed.
  errno = 0;
  file_ = H5Fcreate(out_.temp_path().c_str(), H5F_ACC_EXCL, fcpl.id, fapl.id);
  if (file_ < 0)
    throw Error("cannot create '" + path + "': the HDF5 library refused its temporary" +
                (errno ? std::string(" (") + std::strerror(errno) + ")" : std::string()));
}

H5Writer::~H5Writer() {
  for (auto& g : groups_) H5Gclose(g.second);
  if (file_ >= 0) H5Fclose(file_);
}

hid_t H5Writer::group(const std::string& name) {
  if (name.empty() || name == "/") return file_;
  for (auto& g : groups_)
    if (g.first == name) return g.second;
  Handle gcpl{object_plist(H5P_GROUP_CREATE), H5Pclose};
  hid_t g = H5Gcreate2(file_, name.c_str(), H5P_DEFAULT, gcpl.id, H5P_DEFAULT);
  if (g < 0) throw Error("cannot create group '" + name + "' in '" + out_.path() + "'");
  groups_.emplace_back(name, g);
  return g;
}

void H5Writer::attributes(const std::string& grp, const Attributes& attrs) {
  const hid_t g = group(grp);
  for (const auto& [k, v] : attrs.items()) write_attribute(g, k, v, "'" + out_.path() + "'");
}

void H5Writer::write_dataset(const std::string& name, hid_t type, const void* data,
                             const std::vector<hsize_t>& dims, const std::string& units) {
  Handle space{H5Screate_simple(int(dims.size()), dims.data(), nullptr), H5Sclose};
  Handle dcpl{object_plist(H5P_DATASET_CREATE), H5Pclose};
  Handle ds{H5Dcreate2(file_, name.c_str(), type, space.id, H5P_DEFAULT, dcpl.id, H5P_DEFAULT), H5Dclose};
  if (ds.id < 0) throw Error("cannot create dataset '" + name + "' in '" + out_.path() + "'");
  std::size_t count = 1;
  for (auto d : dims) count *= d;
  if (count > 0 && H5Dwrite(ds.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    throw Error("cannot write dataset '" + name + "' in '" + out_.path() + "'");
  if (!units.empty()) {
    Attributes a;
    a.set("units", units);
    for (const auto& [k, v] : a.items()) write_attribute(ds.id, k, v, "'" + out_.path() + "'");
  }
}

void H5Writer::dataset(const std::string& name, const std::vector<double>& data, const std::vector<hsize_t>& dims,
                       const std::string& units) {
  write_dataset(name, H5T_IEEE_F64LE, data.data(), dims, units);
}

void H5Writer::dataset(const std::string& name, const std::vector<std::int64_t>& data, const std::string& units) {
  write_dataset(name, H5T_STD_I64LE, data.data(), {hsize_t(data.size())}, units);
}

void H5Writer::dataset(const std::string& name, const std::vector<std::uint8_t>& data, const std::string& units) {
  write_dataset(name, H5T_STD_U8LE, data.data(), {hsize_t(data.size())}, units);
}

void H5Writer::commit() {
  for (auto& g : groups_) H5Gclose(g.second);
  groups_.clear();
  const herr_t status = H5Fclose(file_);
  file_ = -1;
  if (status < 0) throw Error("cannot finish writing '" + out_.path() + "'");
  out_.commit();
}

H5Reader::H5Reader(const std::string& path) : path_(path) {
  hdf5_quiet();
  FILE* probe = std::fopen(path.c_str(), "rb");
  if (!probe) throw Error("cannot read '" + path + "': " + std::strerror(errno));
  std::fclose(probe);
  if (H5Fis_hdf5(path.c_str()) <= 0) throw Error("'" + path + "' is not an HDF5 file (or is truncated)");
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) throw Error("'" + path + "': cannot open as HDF5 (truncated or corrupt)");
}

H5Reader::~H5Reader() {
  if (file_ >= 0) H5Fclose(file_);
}

bool H5Reader::has(const std::string& name) const {
  if (name == "/") return true;
  return H5Lexists(file_, name.c_str(), H5P_DEFAULT) > 0;
}

Attributes H5Reader::attributes(const std::string& object) const {
  Attributes out;
  if (!has(object)) throw Error("'" + path_ + "': missing '" + object + "'");
  Handle obj{H5Oopen(file_, object.c_str(), H5P_DEFAULT), H5Oclose};
  if (obj.id < 0) throw Error("'" + path_ + "': cannot open '" + object + "'");
  hsize_t idx = 0;
  if (H5Aiterate2(obj.id, H5_INDEX_CRT_ORDER, H5_ITER_INC, &idx, collect_attr, &out) < 0) {
    idx = 0;
    out = Attributes();
    if (H5Aiterate2(obj.id, H5_INDEX_NAME, H5_ITER_INC, &idx, collect_attr, &out) < 0)
      throw Error("'" + path_ + "': cannot read the attributes of '" + object + "' (corrupt file)");
  }
  return out;
}

namespace {
// What the schema's datasets may hold: the element class and size the caller reads.
struct Expected {
  H5T_class_t cls;
  std::size_t size;
  const char* name;
};

template <class T>
std::vector<T> read_all(hid_t file, const std::string& path, const std::string& name, hid_t memtype,
                        const Expected& want, std::vector<hsize_t>& dims) {
  if (H5Lexists(file, name.c_str(), H5P_DEFAULT) <= 0) throw Error("'" + path + "': missing dataset '" + name + "'");
  Handle ds{H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose};
  if (ds.id < 0) throw Error("'" + path + "': cannot open dataset '" + name + "'");
  {
    Handle type{H5Dget_type(ds.id), H5Tclose};
    if (H5Tget_class(type.id) != want.cls || H5Tget_size(type.id) != want.size)
      throw Error("'" + path + "': dataset '" + name + "' is not " + want.name + " (not converted: a granpack file "
                  "stores " + want.name + ")");
  }
  Handle space{H5Dget_space(ds.id), H5Sclose};
  const int rank = H5Sget_simple_extent_ndims(space.id);
  if (rank < 1 || rank > 4) throw Error("'" + path + "': dataset '" + name + "' has an unexpected shape");
  dims.assign(rank, 0);
  H5Sget_simple_extent_dims(space.id, dims.data(), nullptr);
  // Before allocating: the declared shape must fit in what the file can hold (its size; 1100x for
  // compressed chunks, above deflate's largest ratio of ~1032), and no data may live outside the file.
  Handle dcpl{H5Dget_create_plist(ds.id), H5Pclose};
  const H5D_layout_t layout = H5Pget_layout(dcpl.id);
  if (layout == H5D_VIRTUAL || H5Pget_external_count(dcpl.id) > 0)
    throw Error("'" + path + "': dataset '" + name + "' keeps its data outside the file (not read)");
  const bool filtered = layout == H5D_CHUNKED && H5Pget_nfilters(dcpl.id) > 0;
  struct stat st {};
  const double file_bytes = ::stat(path.c_str(), &st) == 0 ? double(st.st_size) : 0.0;
  double declared = double(want.size);
  std::size_t count = 1;
  for (auto d : dims) {
    declared *= double(d);
    count *= std::size_t(d);
  }
  if (declared > (filtered ? 1100.0 : 1.0) * file_bytes)
    throw Error("'" + path + "': dataset '" + name + "' declares " + format_double(declared) + " bytes, more than " +
                (filtered ? "a compressed " : "") + "file of " + format_double(file_bytes) +
                " bytes can hold (truncated or corrupt)");
  std::vector<T> data = huge_vector<T>(count);
  if (count > 0 && H5Dread(ds.id, memtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
    throw Error("'" + path + "': cannot read dataset '" + name + "' (truncated or corrupt)");
  return data;
}
}  // namespace

std::vector<double> H5Reader::doubles(const std::string& name, std::vector<hsize_t>& dims) const {
  return read_all<double>(file_, path_, name, H5T_NATIVE_DOUBLE, {H5T_FLOAT, 8, "float64"}, dims);
}

std::vector<std::int64_t> H5Reader::ints(const std::string& name) const {
  std::vector<hsize_t> dims;
  return read_all<std::int64_t>(file_, path_, name, H5T_NATIVE_INT64, {H5T_INTEGER, 8, "int64"}, dims);
}

std::vector<std::uint8_t> H5Reader::bytes(const std::string& name) const {
  std::vector<hsize_t> dims;
  return read_all<std::uint8_t>(file_, path_, name, H5T_NATIVE_UINT8, {H5T_INTEGER, 1, "uint8"}, dims);
}

}  // namespace granpack
