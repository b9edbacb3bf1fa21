# One doctest executable per module; every TEST_CASE becomes its own ctest entry so that
# `ctest -j2` spreads them and a failure names the check. Each links only the library it
# checks, so the linker keeps the solvers apart: test_lbm the fluid solver, test_dem the
# particle solver (and the DEM scenes of verify/dem/ the tests build systems from), test_verify
# the verification problems, test_coupling the composer and the command line.
include(doctest)
set(PROPPANT_TEST_LIBS_lbm proppant_lbm)
set(PROPPANT_TEST_LIBS_dem proppant_dem proppant_verify_dem)
set(PROPPANT_TEST_LIBS_verify proppant_verify proppant_bench)
set(PROPPANT_TEST_LIBS_coupling proppant_app)
# doctest's main is compiled once for the four executables (20 s of CPU each in the sanitizer tree).
add_library(proppant_test_main OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(proppant_test_main PRIVATE doctest::doctest)
# The test files of a module are an object library: they compile while the libraries do (an
# executable's own files would wait for every library it links and for the proppant program the
# tests run); only the link of test_<module> waits.
foreach(module lbm dem verify coupling)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  add_library(test_${module}_objects OBJECT ${sources})
  target_link_libraries(test_${module}_objects PRIVATE ${PROPPANT_TEST_LIBS_${module}} doctest::doctest)
  target_compile_definitions(test_${module}_objects PRIVATE
    PROPPANT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    PROPPANT_CASES_DIR="${PROJECT_SOURCE_DIR}/cases"
    PROPPANT_BINARY="$<TARGET_FILE:proppant>")
  add_executable(test_${module})
  target_link_libraries(test_${module} PRIVATE proppant_test_main test_${module}_objects
    ${PROPPANT_TEST_LIBS_${module}} doctest::doctest)
  add_dependencies(test_${module} proppant)
  doctest_discover_tests(test_${module} TEST_PREFIX "${module}: " PROPERTIES TIMEOUT 600)
endforeach()
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/test_cost.cmake)
