# The fluid library: knows nothing of dem/ or coupling/.
file(GLOB PROPPANT_LBM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(proppant_lbm STATIC ${PROPPANT_LBM_SOURCES})
target_include_directories(proppant_lbm PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(proppant_lbm PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen)
# The kernels' only libm call in a lane loop is the Smagorinsky sqrt (lbm/smagorinsky.hpp): with
# errno semantics GCC keeps a scalar call path and will not vectorize it, and `#pragma GCC
# optimize` cannot lift that (the builtin's attributes come from the command line). No code here
# reads errno.
file(GLOB PROPPANT_LBM_KERNELS ${CMAKE_CURRENT_SOURCE_DIR}/kernel_*.cpp)
set(PROPPANT_KERNEL_OPTIONS -fno-math-errno)
# In the sanitizer tree, two UBSan checks on every load and address computation make up about
# half of the instrumented kernels' compile time (288 instances): null (a null access) and
# pointer-overflow (address arithmetic wrapping). In these kernels either can only come from a bad
# pointer or index, and AddressSanitizer reports the access itself, so only these two are left out
# here; every other UBSan check and all of ASan stay on.
# The kernels' optimisation level in that tree is a knob: -O1 compiles fastest, -O2 vectorizes
# the lane loops (faster sanitizer tests, slower to compile).
set(PROPPANT_SANITIZE_KERNEL_OPT -O1 CACHE STRING "Optimisation flag of the LBM kernels in the sanitizer tree")
if(PROPPANT_SANITIZE)
  list(APPEND PROPPANT_KERNEL_OPTIONS -fno-sanitize=null,pointer-overflow ${PROPPANT_SANITIZE_KERNEL_OPT})
endif()
set_source_files_properties(${PROPPANT_LBM_KERNELS} PROPERTIES COMPILE_OPTIONS "${PROPPANT_KERNEL_OPTIONS}")
