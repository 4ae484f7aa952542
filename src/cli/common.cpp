#include <cstdio>
#include <filesystem>

#include "cli/commands.hpp"
#include "util/atomic_file.hpp"
#include "util/error.hpp"
#include "util/options.hpp"

namespace granpack {

void print_json(const Json& j) {
  const std::string s = j.dump();
  std::fwrite(s.data(), 1, s.size(), stdout);
  std::fputc('\n', stdout);
  std::fflush(stdout);
}

void declare_timing_option(Options& o) {
  o.value("--timing", "FILE", "with --json: the clock times and rates go to FILE (written atomically), not stdout");
}

void check_timing_target(const Options& o, const std::vector<std::string>& inputs,
                         const std::vector<std::string>& outputs) {
  if (!o.has("--timing")) return;
  if (!o.has("--json")) throw UsageError("--timing needs --json");
  const std::string timing = o.get_string("--timing");
  check_output_target(timing, inputs);
  // The other outputs may not exist yet: compare their names, with "..", "." and links resolved.
  namespace fs = std::filesystem;
  std::error_code e1, e2;
  const fs::path t = fs::weakly_canonical(timing, e1);
  for (const auto& out : outputs)
    if (!e1 && t == fs::weakly_canonical(out, e2) && !e2)
      throw UsageError("refusing to write '" + timing + "': it is also the output '" + out + "'");
}

void print_json(Json j, const Options& o) {
  if (o.has("--timing")) {
    const Json timing = j.take_keys([](const std::string& key) {
      const auto ends = [&](const std::string& suffix) {
        return key.size() >= suffix.size() && key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0;
      };
      return ends("_seconds") || ends("_per_second");
    });
    write_text_atomic(o.get_string("--timing"), timing.dump() + "\n");
  }
  print_json(j);
}

}  // namespace granpack
