// The test runner of the geometry library's unit tests (Catch2 v2 supplies main()).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
