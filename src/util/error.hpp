// One exception type for every user-facing failure: its message is the one line the user sees on stderr
// ("granpack: <message>"), so it must name the file, option or value at fault.
#pragma once
#include <stdexcept>
#include <string>

namespace granpack {

struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A wrong command line (unknown option, missing value): exit status 2, like other Unix tools.
struct UsageError : Error {
  using Error::Error;
};

}  // namespace granpack
