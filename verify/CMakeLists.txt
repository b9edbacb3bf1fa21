# Verification problems with exact or published answers (`proppant verify`), one library per
# solver so that each solver's tests link only what they check:
#   proppant_verify_dem  DEM scenes and problems (links proppant_dem only)
#   proppant_verify_lbm  fluid problems and the exact slot-flow profiles (lbm + coupling geometry)
#   proppant_verify      the registry and the record printer
file(GLOB PROPPANT_VERIFY_DEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dem/*.cpp)
add_library(proppant_verify_dem STATIC ${PROPPANT_VERIFY_DEM_SOURCES})
target_include_directories(proppant_verify_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(proppant_verify_dem PUBLIC proppant_dem)
target_compile_definitions(proppant_verify_dem PRIVATE PROPPANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

file(GLOB PROPPANT_VERIFY_LBM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lbm/*.cpp)
add_library(proppant_verify_lbm STATIC ${PROPPANT_VERIFY_LBM_SOURCES})
target_link_libraries(proppant_verify_lbm PUBLIC proppant_lbm proppant_coupling)

add_library(proppant_verify STATIC ${CMAKE_CURRENT_SOURCE_DIR}/report.cpp)
target_link_libraries(proppant_verify PUBLIC proppant_verify_lbm proppant_verify_dem
  tomlplusplus::tomlplusplus)
