# The command line: the case file (TOML reader, loader, setup) and one cmd_<name>.cpp per
# subcommand; `verify` and `bench` run what verify/ and bench/ register.
file(GLOB PROPPANT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER PROPPANT_APP_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(proppant_app STATIC ${PROPPANT_APP_SOURCES})
target_link_libraries(proppant_app PUBLIC proppant_coupling proppant_verify proppant_bench
  CLI11::CLI11 tomlplusplus::tomlplusplus)
target_compile_definitions(proppant_app PRIVATE PROPPANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(proppant main.cpp)
target_link_libraries(proppant PRIVATE proppant_app)
set_target_properties(proppant PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
