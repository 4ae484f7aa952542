// granpack: generate and analyse packings of equal spheres. Git-style subcommands; every failure is one line
// on stderr ("granpack: ...") and a non-zero exit (2 for a wrong command line, 1 for bad input or data).
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "cli/commands.hpp"
#include "granpack/version.hpp"
#include "util/error.hpp"

namespace {

struct Command {
  const char* name;
  int (*run)(int, char**);
  const char* help;
};

const Command kCommands[] = {
    {"generate", granpack::cmd_generate, "make a packing: poisson | ls (Lubachevsky-Stillinger) | jt (Jodrey-Tory)"},
    {"import", granpack::cmd_import, "read a text packing (periodic or bounded) into the HDF5 format"},
    {"export", granpack::cmd_export, "write a packing as text (x y z, 17 significant digits)"},
    {"info", granpack::cmd_info, "describe a packing file"},
    {"voronoi", granpack::cmd_voronoi, "per-grain Voronoi volumes, sigma_v, k (moment and ML), chi"},
    {"cna", granpack::cmd_cna, "common-neighbour fractions p(q) and Delta at one or more cutoffs"},
};

void usage(std::FILE* out) {
  std::fprintf(out, "usage: granpack <command> [options]   (granpack <command> --help for each)\n\ncommands:\n");
  for (const auto& c : kCommands) std::fprintf(out, "  %-9s %s\n", c.name, c.help);
  std::fprintf(out, "\nAll lengths are in sphere diameters (d = 1). granpack %s\n", granpack::kVersion);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    usage(stderr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    usage(stdout);
    return 0;
  }
  if (name == "--version") {
    std::printf("granpack %s\n", granpack::kVersion);
    return 0;
  }
  for (const auto& c : kCommands) {
    if (name != c.name) continue;
    try {
      return c.run(argc - 2, argv + 2);
    } catch (const granpack::UsageError& e) {
      std::fprintf(stderr, "granpack %s: %s\n", c.name, granpack::printable(e.what()).c_str());
      return 2;
    } catch (const std::bad_alloc&) {
      std::fprintf(stderr, "granpack %s: out of memory\n", c.name);
      return 1;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "granpack %s: %s\n", c.name, granpack::printable(e.what()).c_str());
      return 1;
    }
  }
  std::fprintf(stderr, "granpack: unknown command '%s' (see granpack --help)\n", granpack::printable(name).c_str());
  return 2;
}
