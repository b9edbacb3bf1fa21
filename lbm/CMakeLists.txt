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
# In the sanitizer tree, UBSan's null-pointer checks on every load make up more than a third of
# the kernels' compile time (288 instances); AddressSanitizer already reports any access through
# a null or wild pointer in them, so only that one UBSan check is left out here.
if(PROPPANT_SANITIZE)
  list(APPEND PROPPANT_KERNEL_OPTIONS -fno-sanitize=null)
endif()
set_source_files_properties(${PROPPANT_LBM_KERNELS} PROPERTIES COMPILE_OPTIONS "${PROPPANT_KERNEL_OPTIONS}")
