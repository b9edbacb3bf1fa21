# The fluid library: knows nothing of dem/ or coupling/.
file(GLOB PROPPANT_LBM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(proppant_lbm STATIC ${PROPPANT_LBM_SOURCES})
target_include_directories(proppant_lbm PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(proppant_lbm PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen)
