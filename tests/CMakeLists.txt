# One doctest executable per module; every TEST_CASE becomes its own ctest entry so that
# `ctest -j2` spreads them and a failure names the check.
include(doctest)
foreach(module lbm dem coupling)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  add_executable(test_${module} ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${sources})
  target_link_libraries(test_${module} PRIVATE proppant_coupling doctest::doctest)
  target_compile_definitions(test_${module} PRIVATE
    PROPPANT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    PROPPANT_CASES_DIR="${PROJECT_SOURCE_DIR}/cases"
    PROPPANT_BINARY="$<TARGET_FILE:proppant>")
  add_dependencies(test_${module} proppant)
  doctest_discover_tests(test_${module} TEST_PREFIX "${module}: " PROPERTIES TIMEOUT 600)
endforeach()
