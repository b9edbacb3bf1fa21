# The particle library: knows nothing of lbm/ or coupling/.
file(GLOB PROPPANT_DEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(proppant_dem STATIC ${PROPPANT_DEM_SOURCES})
target_include_directories(proppant_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(proppant_dem PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen)
