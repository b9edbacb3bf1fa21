# Verification problems with exact or published answers (`proppant verify`):
#   proppant_verify_dem  the DEM scenes of the thesis slot, the impact and incline engines and
#                        their measurements (links proppant_dem only; the DEM tests and the
#                        benchmarks build systems from them)
#   proppant_verify      the problems, one file each (verify/lbm/, verify/dem/, verify/coupled/), the registry
#                        and the record printer
set(PROPPANT_VERIFY_DEM_SCENES scenes.cpp verification.cpp verification_bed.cpp verification_pour.cpp)
list(TRANSFORM PROPPANT_VERIFY_DEM_SCENES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/dem/)
add_library(proppant_verify_dem STATIC ${PROPPANT_VERIFY_DEM_SCENES})
target_include_directories(proppant_verify_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(proppant_verify_dem PUBLIC proppant_dem)

file(GLOB PROPPANT_VERIFY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/lbm/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/dem/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/coupled/*.cpp)
list(REMOVE_ITEM PROPPANT_VERIFY_SOURCES ${PROPPANT_VERIFY_DEM_SCENES})
add_library(proppant_verify STATIC ${PROPPANT_VERIFY_SOURCES})
target_link_libraries(proppant_verify PUBLIC proppant_verify_dem proppant_lbm proppant_coupling
  tomlplusplus::tomlplusplus)
target_compile_definitions(proppant_verify PRIVATE PROPPANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
