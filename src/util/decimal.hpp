// Numbers as people and file names read them.
#pragma once
#include <string>

namespace granpack {

// The shortest decimal (%.Ng, N <= 17) that parses back to exactly x: "1.255", not "1.2549999999999999".
std::string shortest_decimal(double x);

}  // namespace granpack
