# Throughput benchmarks (`proppant bench lbm|dem`) and the LIGGGHTS comparison (bench/liggghts/).
file(GLOB PROPPANT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(proppant_bench STATIC ${PROPPANT_BENCH_SOURCES})
target_link_libraries(proppant_bench PUBLIC proppant_verify CLI11::CLI11)
target_compile_options(proppant_bench PRIVATE ${PROPPANT_CLI_OPT})
# The files that include CLI11 as one unit (coupling/app/CMakeLists.txt says why).
file(GLOB PROPPANT_BENCH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_lbm.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bench_dem.cpp)
set_source_files_properties(${PROPPANT_BENCH_CLI_SOURCES} PROPERTIES UNITY_GROUP cli)
# (With PROPPANT_UNITY the whole target is one unit instead.)
if(NOT PROPPANT_UNITY)
  set_target_properties(proppant_bench PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
endif()
