// Catch2 entry point of the render tests.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
