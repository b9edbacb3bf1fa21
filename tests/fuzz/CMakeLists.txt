# libFuzzer targets (docs/robustness.md): built only with -DPROPPANT_FUZZ=ON and clang
# (tools/fuzz.sh). Each target compiles just the readers it attacks, instrumented for coverage
# and AddressSanitizer + UndefinedBehaviorSanitizer; the solvers are not needed.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "PROPPANT_FUZZ needs clang (libFuzzer): CXX=clang++ cmake -DPROPPANT_FUZZ=ON ...")
endif()
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(tomlplusplus REQUIRED)
set(src ${PROJECT_SOURCE_DIR})
add_library(proppant_fuzz_readers STATIC
  ${src}/coupling/app/case_loader.cpp ${src}/coupling/app/toml_reader.cpp
  ${src}/coupling/geometry.cpp ${src}/coupling/vtk_io.cpp ${src}/dem/size_distribution.cpp
  ${src}/coupling/checkpoint/checkpoint_file.cpp ${src}/coupling/checkpoint/run_counters.cpp
  ${src}/coupling/checkpoint/coupled_state.cpp ${src}/coupling/monitors/equilibrium.cpp
  ${src}/coupling/drag/drag_laws.cpp ${src}/coupling/driver/patches.cpp ${src}/coupling/exchange/scheme.cpp
  ${src}/coupling/exchange/reaction.cpp)
target_include_directories(proppant_fuzz_readers PUBLIC ${src})
target_compile_options(proppant_fuzz_readers PUBLIC -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g -O1)
target_link_options(proppant_fuzz_readers PUBLIC -fsanitize=address,undefined)
target_link_libraries(proppant_fuzz_readers PUBLIC tomlplusplus::tomlplusplus
  VTK::CommonCore VTK::CommonDataModel VTK::IOXML)
foreach(t case_loader vti raw checkpoint)
  add_executable(fuzz_${t} fuzz_${t}.cpp fuzz_entry.cpp)
  target_link_libraries(fuzz_${t} PRIVATE proppant_fuzz_readers)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()

# The DEM state reader (dem/checkpoint.hpp) with the DEM it restores into: the DEM library itself,
# built here with the same instrumentation.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
file(GLOB dem_sources CONFIGURE_DEPENDS ${src}/dem/*.cpp)
add_library(proppant_fuzz_dem STATIC ${dem_sources})
target_include_directories(proppant_fuzz_dem PUBLIC ${src})
target_compile_options(proppant_fuzz_dem PUBLIC -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g -O1)
target_link_options(proppant_fuzz_dem PUBLIC -fsanitize=address,undefined)
target_link_libraries(proppant_fuzz_dem PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen)
add_executable(fuzz_dem_state fuzz_dem_state.cpp)
target_link_libraries(fuzz_dem_state PRIVATE proppant_fuzz_dem)
target_link_options(fuzz_dem_state PRIVATE -fsanitize=fuzzer)
set_target_properties(fuzz_dem_state PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
