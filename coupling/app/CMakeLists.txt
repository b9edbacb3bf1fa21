# The command line: the case file (TOML reader, loader, setup) and one cmd_<name>.cpp per
# subcommand; `verify` and `bench` run what verify/ and bench/ register.
file(GLOB PROPPANT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER PROPPANT_APP_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(proppant_app STATIC ${PROPPANT_APP_SOURCES})
target_link_libraries(proppant_app PUBLIC proppant_coupling proppant_verify proppant_bench
  CLI11::CLI11 tomlplusplus::tomlplusplus)
target_compile_definitions(proppant_app PRIVATE PROPPANT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

target_compile_options(proppant_app PRIVATE ${PROPPANT_CLI_OPT})
# CLI11 (Debian's, header-only) costs about 7 s of compile in every file that includes it, at any
# optimisation level (its global validator objects and their code are emitted in each): the
# files that register subcommands compile as one unit (docs/journal/suite-cost.md).
file(GLOB PROPPANT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
set_source_files_properties(${PROPPANT_CLI_SOURCES} PROPERTIES UNITY_GROUP cli)
# (With PROPPANT_UNITY the whole target is one unit instead.)
if(NOT PROPPANT_UNITY)
  set_target_properties(proppant_app PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
endif()
# main.cpp (CLI11's parser, one of the slowest files) as an object library: it then compiles
# while the libraries do, instead of after them with one core idle (an executable's own files
# wait for every library it links).
add_library(proppant_main OBJECT main.cpp)
target_link_libraries(proppant_main PRIVATE proppant_app)
target_compile_options(proppant_main PRIVATE ${PROPPANT_CLI_OPT})
add_executable(proppant)
target_link_libraries(proppant PRIVATE proppant_main proppant_app)
set_target_properties(proppant PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
