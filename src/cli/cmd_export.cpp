// granpack export F.h5 --out FILE: text with a '#' header, x y z at 17 significant digits (exact round trip).
#include "cli/commands.hpp"
#include "io/text_packing.hpp"
#include "util/atomic_file.hpp"
#include "util/options.hpp"

namespace granpack {

int cmd_export(int argc, char** argv) {
  Options o("granpack export F.h5 --out FILE",
            "Write a packing as text: '#' header lines (n, box or bounded, provenance), then x y z per grain\n"
            "in sphere diameters at 17 significant digits, so that importing it again is exact.");
  o.positional("F.h5", "packing file").value("--out", "FILE", "output text file (written atomically), or - for stdout");
  if (!o.parse(argc, argv)) return 0;
  const std::string out = o.get_string("--out");
  if (out != "-") check_output_target(out, {o.positional_arg(0)});
  write_text_atomic(out, export_text(read_packing(o.positional_arg(0))));
  return 0;
}

}  // namespace granpack
