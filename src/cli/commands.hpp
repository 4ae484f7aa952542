// The subcommands of granpack. Each lives in its own cli/cmd_<name>.cpp, parses its own options with
// util/options.hpp and calls the library; main.cpp only dispatches. argv holds the words after the
// subcommand's name.
#pragma once
#include <string>

#include "util/json.hpp"

namespace granpack {

int cmd_generate(int argc, char** argv);  // dispatches poisson | ls | jt
int cmd_generate_poisson(int argc, char** argv);
int cmd_generate_ls(int argc, char** argv);
int cmd_generate_jt(int argc, char** argv);
int cmd_import(int argc, char** argv);
int cmd_export(int argc, char** argv);
int cmd_info(int argc, char** argv);
int cmd_voronoi(int argc, char** argv);
int cmd_cna(int argc, char** argv);

// Prints one JSON object on stdout (one line, then newline).
void print_json(const Json& j);

}  // namespace granpack
