// Thin RAII over the HDF5 C API with the project's reproducibility policy built in: object time tracking off
// on the file, every group and every dataset, libver bounds pinned (v1.8 format), fixed-length strings. So the
// same content always gives the same bytes. Reading silences HDF5's error stack and turns every failure into
// one Error line naming the file. Writers go through AtomicOutput.
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

#include "io/attributes.hpp"
#include "util/atomic_file.hpp"

namespace granpack {

class H5Writer {
 public:
  explicit H5Writer(const std::string& path);  // creates the temporary file
  ~H5Writer();
  H5Writer(const H5Writer&) = delete;
  H5Writer& operator=(const H5Writer&) = delete;

  // Attributes on "/" or on a group (created on first use, "/summary" style paths).
  void attributes(const std::string& group, const Attributes& attrs);
  void dataset(const std::string& name, const std::vector<double>& data, const std::vector<hsize_t>& dims,
               const std::string& units);
  void dataset(const std::string& name, const std::vector<std::int64_t>& data, const std::string& units);
  void dataset(const std::string& name, const std::vector<std::uint8_t>& data, const std::string& units);
  void commit();  // close and rename into place; without it nothing is left behind

 private:
  hid_t group(const std::string& name);
  void write_dataset(const std::string& name, hid_t type, const void* data, const std::vector<hsize_t>& dims,
                     const std::string& units);
  AtomicOutput out_;
  hid_t file_ = -1;
  std::vector<std::pair<std::string, hid_t>> groups_;
};

class H5Reader {
 public:
  explicit H5Reader(const std::string& path);  // throws Error "<path>: not an HDF5 file" etc.
  ~H5Reader();
  H5Reader(const H5Reader&) = delete;
  H5Reader& operator=(const H5Reader&) = delete;

  bool has(const std::string& name) const;
  Attributes attributes(const std::string& object) const;
  // A float64 dataset with its dimensions.
  std::vector<double> doubles(const std::string& name, std::vector<hsize_t>& dims) const;
  std::vector<std::int64_t> ints(const std::string& name) const;
  std::vector<std::uint8_t> bytes(const std::string& name) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  hid_t file_ = -1;
};

// The root's format and format_version must be the ones given (a string and the integer 1 today); throws
// "'<path>' is not a <what> (...)" or names the unsupported version.
void check_format(const Attributes& root, const std::string& path, const std::string& format,
                  const std::string& what, std::int64_t version);

// Call once before any HDF5 use: silences the library's own error printing.
void hdf5_quiet();

}  // namespace granpack
