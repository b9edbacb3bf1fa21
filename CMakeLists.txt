cmake_minimum_required(VERSION 3.25)
project(proppant VERSION 0.1.0 LANGUAGES CXX)

# Proppant transport in fracture networks: D3Q19 LBM (lbm/) + Hertz-Mindlin DEM (dem/),
# composed only in coupling/; verify/ and bench/ hold the verification problems and the
# benchmarks, coupling/app/ the command line. See README.md and docs/.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# A static library does not need the libraries it uses to compile, only the final link does:
# without this, `make -j` compiles the libraries one after another (lbm, coupling, verify, bench,
# app) and a core idles behind each library's slowest file.
set(CMAKE_OPTIMIZE_DEPENDENCIES ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# -march=native makes binaries non-portable: on for ./run demo, off for CI.
option(PROPPANT_NATIVE "Compile with -march=native" OFF)
option(PROPPANT_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(PROPPANT_TSAN "Build with ThreadSanitizer" OFF)
# libgomp is not TSan-aware (false races at every fork/join/barrier); LLVM's libomp implements
# the GOMP_* ABI that g++ -fopenmp emits and reports its synchronisation to TSan through Archer.
option(PROPPANT_TSAN_LIBOMP "Link LLVM's libomp instead of libgomp (for PROPPANT_TSAN, tools/tsan.sh)" OFF)
option(PROPPANT_TESTS "Build the test suite" ON)
# libFuzzer targets of the input readers only (tests/fuzz/, tools/fuzz.sh); needs clang.
option(PROPPANT_FUZZ "Build only the libFuzzer targets (clang)" OFF)
if(PROPPANT_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
if(PROPPANT_TSAN_LIBOMP)
  find_library(PROPPANT_LIBOMP NAMES omp PATHS /usr/lib/llvm-14/lib NO_DEFAULT_PATH REQUIRED)
  set_property(TARGET OpenMP::OpenMP_CXX PROPERTY INTERFACE_LINK_LIBRARIES "${PROPPANT_LIBOMP}")
endif()
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOLegacy FiltersCore FiltersGeneral)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(PROPPANT_SANITIZE)
  # The sanitizer tree is for the checks, not the speed: -O1 halves the compile time of the
  # instrumented kernels against -O3 (without -march=native the results are the same at any
  # level: see PROPPANT_CLI_OPT below).
  set(CMAKE_CXX_FLAGS_RELEASE "-O1 -DNDEBUG")
elseif(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-O3)
endif()
if(PROPPANT_NATIVE)
  add_compile_options(-march=native)
endif()
if(PROPPANT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# In the sanitizer tree the command line (coupling/app/) and the benchmark drivers (bench/)
# compile at -O0: about 40 % less compile time for those 15 CLI11-heavy files, and the runs the
# tests start spend their time in the libraries and kernels, which keep their level. Results
# cannot change with the level there: without -march=native there is no FMA for g++ to contract
# a*b+c into (it does at -O2 and above, -std=c++20 or not), there is no -ffast-math, and SSE2 has
# no excess precision. The test files keep the tree's level: their callbacks run per cell and
# step (one test ran 2.8 times slower with them at -O0), and the inline functions they emit can
# be the copies the linker keeps for the libraries too.
set(PROPPANT_CLI_OPT "")
if(PROPPANT_SANITIZE AND NOT PROPPANT_NATIVE)
  set(PROPPANT_CLI_OPT -O0)
endif()
if(PROPPANT_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# Unity builds: each library and each test module compiles as one translation unit, so the
# headers every file includes (the standard library, doctest, VTK, Eigen) and the templates they
# instantiate are compiled once per target instead of once per file: half the CPU time of those
# targets in the sanitizer tree (docs/journal/suite-cost.md). On in the sanitizer tree of
# `./run test`; the Release tree there compiles every file alone, as users build, so a file that
# does not compile by itself still fails the suite. The LBM kernel files stay alone (their
# per-file options keep them out of any unity unit).
option(PROPPANT_UNITY "Compile each library and test module as one unit (the sanitizer tree of ./run test)" OFF)
if(PROPPANT_UNITY)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 0)
endif()

add_subdirectory(lbm)
add_subdirectory(dem)
add_subdirectory(coupling)
add_subdirectory(verify)
add_subdirectory(bench)

if(PROPPANT_TESTS)
  find_package(doctest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
