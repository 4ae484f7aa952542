// Placeholder until its issue lands: the command exists (so --help and dispatch are stable) but refuses to run.
#include "cli/commands.hpp"
#include "util/error.hpp"

namespace granpack {

int cmd_cna(int, char**) { throw Error("'cna' is not implemented yet"); }

}  // namespace granpack
