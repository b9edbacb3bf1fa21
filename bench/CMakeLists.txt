# Throughput benchmarks (`proppant bench lbm|dem`) and the LIGGGHTS comparison (bench/liggghts/).
file(GLOB PROPPANT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(proppant_bench STATIC ${PROPPANT_BENCH_SOURCES})
target_link_libraries(proppant_bench PUBLIC proppant_verify CLI11::CLI11)
target_compile_options(proppant_bench PRIVATE ${PROPPANT_CLI_OPT})
