# The particle library: knows nothing of lbm/ or coupling/.
file(GLOB PROPPANT_DEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(proppant_dem STATIC ${PROPPANT_DEM_SOURCES})
target_include_directories(proppant_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(proppant_dem PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen)
# The batched contact law (contact_batch.hpp) vectorizes only if sqrt may skip errno; no result
# changes (the arguments are never negative).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/contact_forces.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
endif()
