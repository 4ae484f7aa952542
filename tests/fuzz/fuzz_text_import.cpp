// libFuzzer target: granpack import's text reader on arbitrary bytes, bounded and periodic (first byte picks
// the options). Any outcome but a packing or granpack::Error is a defect (a crash, a sanitizer report, a hang).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "io/text_packing.hpp"
#include "util/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "fuzz_text_import." + std::to_string(::getpid()) + ".txt";
  if (size == 0) return 0;
  granpack::TextImportOptions opt;
  if (data[0] & 1) opt.periodic_side = 5.0;
  if (data[0] & 2) opt.wrap = opt.periodic_side.has_value();
  if (data[0] & 4) opt.columns = {"id", "x", "y", "z", "r"};
  if (data[0] & 8) opt.diameter = 1e-3;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data + 1, 1, size - 1, f);
  std::fclose(f);
  try {
    const granpack::Packing p = granpack::import_text(path, opt);
    (void)p;
  } catch (const granpack::Error&) {
  }
  std::remove(path.c_str());
  return 0;
}
