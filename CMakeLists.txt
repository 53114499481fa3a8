cmake_minimum_required(VERSION 3.22)
# C is enabled because Debian's VTK links VTK::mpi against MPI::MPI_C.
project(deltasph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DELTASPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DELTASPH_CORE_ONLY "Build only the core and its unit tests (no geometry, io, render, app)" OFF)
option(DELTASPH_TESTS "Build the tests" ON)

add_compile_options(-Wall -Wextra)
if(DELTASPH_SANITIZE)
  # GCC 12 reports false -Wmaybe-uninitialized inside libstdc++'s <regex> (Catch2's main)
  # once the sanitizers instrument it; the Release build keeps the warning.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
                      -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)

add_subdirectory(src)
if(NOT DELTASPH_CORE_ONLY)
  add_subdirectory(decomposition)
  add_subdirectory(geometry)
  add_subdirectory(io)
  add_subdirectory(render)
  add_subdirectory(app)
  add_subdirectory(bench)
endif()

if(DELTASPH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
