// The one Catch2 main for every unit test (v2 single header).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
