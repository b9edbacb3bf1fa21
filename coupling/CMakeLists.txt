# coupling/ composes lbm/ and dem/: units, geometry from case boxes/voxel files, drag, exchange,
# driver, monitors, VTK output. coupling/app/ holds the case file and the command line.
file(GLOB PROPPANT_COUPLING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint/*.cpp)
list(FILTER PROPPANT_COUPLING_SOURCES EXCLUDE REGEX ".*/app/main\\.cpp$")
add_library(proppant_coupling STATIC ${PROPPANT_COUPLING_SOURCES})
target_include_directories(proppant_coupling PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(proppant_coupling PUBLIC proppant_lbm proppant_dem
  CLI11::CLI11 tomlplusplus::tomlplusplus
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
target_compile_definitions(proppant_coupling PUBLIC PROPPANT_VERSION="${PROJECT_VERSION}"
  PROPPANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(proppant app/main.cpp)
target_link_libraries(proppant PRIVATE proppant_coupling)
set_target_properties(proppant PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
