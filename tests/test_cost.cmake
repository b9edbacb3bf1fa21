# Read by ctest after the discovered tests (tests/CMakeLists.txt, TEST_INCLUDE_FILES): the tests
# that take longest get a COST, so that `ctest -j2` starts them first instead of in file order,
# and the suite does not end waiting on a long test that started last. ctest's own record of the
# times (Testing/Temporary/CTestCostData.txt) is not there in a fresh clone, and CMake 3.25 does
# not read it back for test names with spaces. The figures are seconds in the sanitizer tree
# (`ctest -j2` in build-asan of `./run test`); only their order matters. A name that no longer
# matches only loses its place at the front.
set(proppant_test_costs
  "stability: trace relaxation keeps the small thesis T" 100
  "stability: the QR closure keeps the small thesis T" 57
  "verify quick: fluidization pressure drop" 54
  "verify quick: hindered_settling" 26
  "self response: the periodic images" 14
  "stability: central moment keeps the thesis duct" 23
  "verify quick: poiseuille_smagorinsky" 19
  "stability: recursive regularized survives a noisy" 19
  "verify quick: t_junction_split" 18
  "a short pour inserts exactly" 10
  "verify quick: shear_wave_decay" 9
  "insertion is seeded, non-overlapping" 8
  "DEM run with insertion saved mid-way" 8
  "velocity inlet and pressure outlet carry the prescribed mass flux" 6
  "flow monitor: steady slot flow" 5)
foreach(test IN LISTS test_lbm_TESTS test_dem_TESTS test_verify_TESTS test_coupling_TESTS)
  set(i 0)
  list(LENGTH proppant_test_costs n)
  while(i LESS n)
    list(GET proppant_test_costs ${i} pattern)
    math(EXPR j "${i} + 1")
    list(GET proppant_test_costs ${j} cost)
    string(FIND "${test}" "${pattern}" at)
    if(at GREATER -1)
      set_tests_properties("${test}" PROPERTIES COST ${cost})
      break()
    endif()
    math(EXPR i "${i} + 2")
  endwhile()
endforeach()
