# The command line: the case file (TOML reader, loader, setup) and one cmd_<name>.cpp per
# subcommand; `verify` and `bench` run what verify/ and bench/ register.
file(GLOB PROPPANT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER PROPPANT_APP_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(proppant_app STATIC ${PROPPANT_APP_SOURCES})
target_link_libraries(proppant_app PUBLIC proppant_coupling proppant_verify proppant_bench
  CLI11::CLI11 tomlplusplus::tomlplusplus)
target_compile_definitions(proppant_app PRIVATE PROPPANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

target_compile_options(proppant_app PRIVATE ${PROPPANT_CLI_OPT})
# main.cpp (CLI11's parser, one of the slowest files) as an object library: it then compiles
# while the libraries do, instead of after them with one core idle (an executable's own files
# wait for every library it links).
add_library(proppant_main OBJECT main.cpp)
target_link_libraries(proppant_main PRIVATE proppant_app)
target_compile_options(proppant_main PRIVATE ${PROPPANT_CLI_OPT})
add_executable(proppant)
target_link_libraries(proppant PRIVATE proppant_main proppant_app)
set_target_properties(proppant PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
