// granpack import FILE --out F.h5 (--periodic L | --bounded) [--diameter D] [--columns LIST] [--wrap]
#include <sstream>

#include "cli/commands.hpp"
#include "io/text_packing.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/options.hpp"

namespace granpack {

int cmd_import(int argc, char** argv) {
  Options o("granpack import FILE --out F.h5 (--periodic L | --bounded) [--diameter D] [--columns LIST] [--wrap] [--json]",
            "Read whitespace-separated sphere centres ('#' starts a comment; TAB and CRLF are fine, other control\n"
            "bytes are errors). 3 columns are x y z, 4 are index x y z when the first holds distinct integers;\n"
            "other layouts need --columns. L and D are in the file's units; the stored packing has d = 1, with\n"
            "coordinates up to 1e50 d in magnitude and a periodic side in [1e-50, 1e50] d. Overlaps are reported\n"
            "(min_distance), not rejected; duplicates, NaN and points outside a periodic box are errors.");
  o.positional("FILE", "text file of sphere centres")
      .value("--out", "F.h5", "output packing (written atomically)")
      .value("--periodic", "L", "periodic cube of side L (file units); points must lie in [0, L)")
      .flag("--bounded", "a bounded sample (e.g. an experiment): no periodic images")
      .value("--diameter", "D", "sphere diameter in the file's units (default 1)")
      .value("--columns", "LIST", "comma-separated column names, x, y and z among them (e.g. id,x,y,z,r)")
      .flag("--wrap", "wrap periodic points into [0, L) instead of rejecting them")
      .flag("--json", "print a JSON summary on stdout");
  if (!o.parse(argc, argv)) return 0;
  if (o.has("--periodic") == o.has("--bounded")) throw UsageError("give exactly one of --periodic L and --bounded");
  if (o.has("--wrap") && !o.has("--periodic")) throw UsageError("--wrap needs --periodic");
  TextImportOptions t;
  if (o.has("--periodic")) t.periodic_side = o.get_double("--periodic");
  t.diameter = o.get_double("--diameter", 1.0);
  if (o.has("--columns")) {
    std::stringstream ss(o.get_string("--columns"));
    std::string c;
    while (std::getline(ss, c, ',')) t.columns.push_back(c);
  }
  t.wrap = o.has("--wrap");
  const std::string out = o.get_string("--out");
  check_output_target(out, {o.positional_arg(0)});
  const Packing p = import_text(o.positional_arg(0), t);
  write_packing(out, p);
  if (o.has("--json")) {
    Json j = Json::object();
    j.set("n", static_cast<long long>(p.size()));
    j.set("box", p.box ? Json(*p.box) : Json());
    j.set("packing_fraction", p.packing_fraction());
    j.set("min_distance", p.summary.get_double("min_distance"));
    print_json(j);
  }
  return 0;
}

}  // namespace granpack
