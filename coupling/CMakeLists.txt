# coupling/ composes lbm/ and dem/: units, geometry from case boxes/voxel files, drag, exchange,
# driver, monitors, VTK output. coupling/app/ holds the case file and the command line.
file(GLOB PROPPANT_COUPLING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/drag/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/exchange/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/driver/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/monitors/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint/*.cpp)
add_library(proppant_coupling STATIC ${PROPPANT_COUPLING_SOURCES})
target_include_directories(proppant_coupling PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(proppant_coupling PUBLIC proppant_lbm proppant_dem
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::IOLegacy VTK::FiltersCore VTK::FiltersGeneral)
# The checkpoint header records the program version (a checkpoint of another version is refused).
target_compile_definitions(proppant_coupling PUBLIC PROPPANT_VERSION="${PROJECT_VERSION}")

add_subdirectory(app)
