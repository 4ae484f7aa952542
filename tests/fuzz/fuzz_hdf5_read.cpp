// libFuzzer target: the packing reader (read_packing: HDF5 checks, then validation) on arbitrary bytes. Any
// outcome but a packing or granpack::Error is a defect, unless the crash is inside libhdf5 itself (a
// documented limit, docs/io-rules.md).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "io/packing.hpp"
#include "util/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "fuzz_hdf5_read." + std::to_string(::getpid()) + ".h5";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    const granpack::Packing p = granpack::read_packing(path);
    (void)p;
  } catch (const granpack::Error&) {
  }
  std::remove(path.c_str());
  return 0;
}
