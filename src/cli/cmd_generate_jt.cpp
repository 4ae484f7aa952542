// Placeholder until its issue lands: the command exists (so --help and dispatch are stable) but refuses to run.
#include "cli/commands.hpp"
#include "util/error.hpp"

namespace granpack {

int cmd_generate_jt(int, char**) { throw Error("'generate_jt' is not implemented yet"); }

}  // namespace granpack
