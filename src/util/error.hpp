// One exception type for every user-facing failure: its message is the one line the user sees on stderr
// ("granpack: <message>"), so it must name the file, option or value at fault.
#pragma once
#include <cstdio>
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

// A message as it may reach a terminal: control bytes (C0, DEL and the UTF-8 spelling of C1) that a file
// name or a file's content brought in are shown as \xHH, so no escape sequence reaches the terminal.
inline std::string printable(const std::string& s) {
  std::string out;
  char hex[8];
  for (std::size_t k = 0; k < s.size(); ++k) {
    const unsigned char c = static_cast<unsigned char>(s[k]);
    const bool c1 = c == 0xc2 && k + 1 < s.size() && static_cast<unsigned char>(s[k + 1]) >= 0x80 &&
                    static_cast<unsigned char>(s[k + 1]) <= 0x9f;
    if (c < 0x20 || c == 0x7f || c1) {
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
      if (c1) {
        std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned char>(s[++k]));
        out += hex;
      }
    } else {
      out += s[k];
    }
  }
  return out;
}

}  // namespace granpack
