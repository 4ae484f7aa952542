// The subcommands of granpack. Each lives in its own cli/cmd_<name>.cpp, parses its own options with
// util/options.hpp and calls the library; main.cpp only dispatches. argv holds the words after the
// subcommand's name.
#pragma once
#include <string>
#include <vector>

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

class Options;

// Prints one JSON object on stdout (one line, then newline).
void print_json(const Json& j);

// --timing FILE, for commands with --json: the keys that differ between identical runs (wall and CPU clock
// times and rates: names ending in _seconds or _per_second) go to FILE, written atomically, instead of
// stdout, whose object is then the same for the same inputs and seed. The workflow stores the two apart
// without another process per job. check_timing_target: before any work (needs --json; FILE is neither an
// input nor another output of the command, however spelt).
void declare_timing_option(Options& o);
void check_timing_target(const Options& o, const std::vector<std::string>& inputs,
                         const std::vector<std::string>& outputs);
void print_json(Json j, const Options& o);

}  // namespace granpack
