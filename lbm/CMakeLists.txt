# The fluid library: knows nothing of dem/ or coupling/.
# The stream-collide instances (kernel_<operator>.cpp) are by far the slowest files of the build:
# each is a target of its own, defined first, so that `make -j` starts them before anything else
# and runs them side by side instead of leaving the last one to finish alone.
file(GLOB PROPPANT_LBM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB PROPPANT_LBM_KERNELS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kernel_*.cpp)
list(REMOVE_ITEM PROPPANT_LBM_SOURCES ${PROPPANT_LBM_KERNELS})
set(kernel_targets)
foreach(kernel IN LISTS PROPPANT_LBM_KERNELS)
  get_filename_component(name ${kernel} NAME_WE)
  add_library(proppant_lbm_${name} OBJECT ${kernel})
  target_include_directories(proppant_lbm_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(proppant_lbm_${name} PRIVATE OpenMP::OpenMP_CXX Eigen3::Eigen)
  list(APPEND kernel_targets proppant_lbm_${name})
endforeach()
add_library(proppant_lbm STATIC ${PROPPANT_LBM_SOURCES})
target_include_directories(proppant_lbm PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(proppant_lbm PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen PRIVATE ${kernel_targets})
# The archive needs the kernels' objects: CMAKE_OPTIMIZE_DEPENDENCIES would drop that dependency.
set_target_properties(proppant_lbm PROPERTIES OPTIMIZE_DEPENDENCIES OFF)
# The kernels' only libm call in a lane loop is the Smagorinsky sqrt (lbm/smagorinsky.hpp): with
# errno semantics GCC keeps a scalar call path and will not vectorize it, and `#pragma GCC
# optimize` cannot lift that (the builtin's attributes come from the command line). No code here
# reads errno.
set(PROPPANT_KERNEL_OPTIONS -fno-math-errno)
# In the sanitizer tree, two UBSan checks on every load and address computation make up about
# half of the instrumented kernels' compile time (288 instances): null (a null access) and
# pointer-overflow (address arithmetic wrapping). In these kernels either can only come from a bad
# pointer or index, and AddressSanitizer reports the access itself, so only these two are left out
# here; every other UBSan check and all of ASan stay on.
# The kernels' optimisation level in that tree is a knob: -O2 vectorizes the lane loops, which
# costs a little more compile time than -O1 for the subset's instances and saves more in the
# tests, whose two small-T stability runs are the sanitizer suite's longest (figures:
# docs/journal/suite-cost.md).
set(PROPPANT_SANITIZE_KERNEL_OPT -O2 CACHE STRING "Optimisation flag of the LBM kernels in the sanitizer tree")
if(PROPPANT_SANITIZE)
  list(APPEND PROPPANT_KERNEL_OPTIONS -fno-sanitize=null,pointer-overflow ${PROPPANT_SANITIZE_KERNEL_OPT})
endif()
set_source_files_properties(${PROPPANT_LBM_KERNELS} PROPERTIES COMPILE_OPTIONS "${PROPPANT_KERNEL_OPTIONS}")

# The sanitizer tree compiles only the kernel instances the test suite selects (kernels_sanitizer.txt,
# made by tools/kernel_coverage.sh); any other stops the program with its name
# (lbm/kernel_select.hpp). The instrumented kernels were most of that tree's compile time.
option(PROPPANT_KERNEL_SUBSET "Compile only the LBM kernel instances in lbm/kernels_sanitizer.txt" ${PROPPANT_SANITIZE})
if(PROPPANT_KERNEL_SUBSET)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kernels_sanitizer.txt)
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/kernels_sanitizer.txt instances REGEX "^[^#]")
  set(inc "// Generated from lbm/kernels_sanitizer.txt by lbm/CMakeLists.txt.\n")
  foreach(instance IN LISTS instances)
    string(APPEND inc "template <> inline constexpr bool kKernelBuilt<${instance}> = true;\n")
  endforeach()
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/include/lbm/kernel_subset.inc CONTENT "${inc}")
  foreach(t IN LISTS kernel_targets)
    target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/include)
  endforeach()
  set_property(SOURCE ${PROPPANT_LBM_KERNELS} APPEND PROPERTY COMPILE_DEFINITIONS PROPPANT_KERNEL_SUBSET)
endif()

# With the subset, the other instances are not compiled; PROPPANT_KERNEL_CHECK_ALL still checks
# that every instance of the product compiles: each kernel file, without the subset, through
# the compiler's front end only (-fsyntax-only instantiates every template but generates no
# code: a few seconds per file against minutes with the optimizer). On in the Release tree of
# `./run test`, which builds the subset to save the optimizer's time (README.md).
include(CMakeDependentOption)
cmake_dependent_option(PROPPANT_KERNEL_CHECK_ALL "Check that every LBM kernel instance compiles (front end only)"
                       ON "PROPPANT_KERNEL_SUBSET;NOT PROPPANT_SANITIZE" OFF)
if(PROPPANT_KERNEL_CHECK_ALL)
  set(stamps)
  get_target_property(eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  set(inc_flags)
  foreach(d IN LISTS eigen_inc)
    list(APPEND inc_flags -isystem ${d})
  endforeach()
  separate_arguments(cxx_flags NATIVE_COMMAND "${CMAKE_CXX_FLAGS}")
  foreach(kernel IN LISTS PROPPANT_LBM_KERNELS)
    get_filename_component(name ${kernel} NAME_WE)
    set(stamp ${CMAKE_CURRENT_BINARY_DIR}/kernel_check/${name}.stamp)
    add_custom_command(
      OUTPUT ${stamp}
      COMMAND ${CMAKE_CXX_COMPILER} ${cxx_flags} -std=c++20 -fopenmp -Wall -Wextra -Wno-unused-parameter
              ${PROPPANT_KERNEL_OPTIONS} -I${PROJECT_SOURCE_DIR} ${inc_flags}
              -fsyntax-only -MD -MF ${stamp}.d -MT ${stamp} ${kernel}
      COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
      DEPENDS ${kernel}
      DEPFILE ${stamp}.d
      COMMENT "Checking that every instance of ${name} compiles (front end only)"
      VERBATIM)
    list(APPEND stamps ${stamp})
  endforeach()
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/kernel_check)
  add_custom_target(proppant_lbm_kernel_check ALL DEPENDS ${stamps})
endif()
