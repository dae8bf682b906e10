cmake_minimum_required(VERSION 3.18)
project(photonshoot VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(PHOTONSHOOT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_package(TinyGLTF CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(GTest REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

add_compile_options(-Wall -Wextra)
if(PHOTONSHOOT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The renderer as a library: every .cpp under src/ but the command line's main.
file(GLOB_RECURSE PHOTONSHOOT_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM PHOTONSHOOT_SOURCES ${CMAKE_SOURCE_DIR}/src/cli/main.cpp)
add_library(photonshoot_core STATIC ${PHOTONSHOOT_SOURCES})
target_include_directories(photonshoot_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(photonshoot_core PUBLIC TinyGLTF::TinyGLTF OpenEXR::OpenEXR PkgConfig::STB)
target_compile_definitions(photonshoot_core PUBLIC PHOTONSHOOT_VERSION="${PROJECT_VERSION}")

add_executable(photonshoot src/cli/main.cpp)
target_link_libraries(photonshoot PRIVATE photonshoot_core)

# The scene generator (scenes/README.md): writes scenes/*.gltf.
add_executable(generate_scenes scenes/generate_scenes.cpp)
target_link_libraries(generate_scenes PRIVATE photonshoot_core)

# The conformance set's generator (notes/formats.md, "Conformance set"):
# writes tests/data/conformance/*.gltf (make conformance).
add_executable(generate_conformance tests/conformance/generate_conformance.cpp)
target_include_directories(generate_conformance PRIVATE ${CMAKE_SOURCE_DIR}/scenes)
target_link_libraries(generate_conformance PRIVATE photonshoot_core)

# Tests: one GoogleTest binary per tests/test_*.cpp, each test a ctest entry.
enable_testing()
include(GoogleTest)
file(GLOB PHOTONSHOOT_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/test_*.cpp)
foreach(test_source ${PHOTONSHOOT_TESTS})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(${test_name} ${test_source})
  target_link_libraries(${test_name} PRIVATE photonshoot_core GTest::gtest_main)
  target_compile_definitions(${test_name} PRIVATE
    PHOTONSHOOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    PHOTONSHOOT_BINARY="$<TARGET_FILE:photonshoot>"
    GENERATE_SCENES_BINARY="$<TARGET_FILE:generate_scenes>")
  add_dependencies(${test_name} photonshoot generate_scenes generate_conformance pixel_hash)
  target_compile_definitions(${test_name} PRIVATE PHOTONSHOOT_TEST_DATA_DIR="${CMAKE_BINARY_DIR}/test-data")
  set(fixture "")
  if(test_name STREQUAL "test_sppm_cornell" OR test_name STREQUAL "test_metropolis_methods")
    set(fixture FIXTURES_REQUIRED cornell_reference)
  elseif(test_name STREQUAL "test_conformance")
    set(fixture FIXTURES_REQUIRED conformance_runs)
  endif()
  gtest_discover_tests(${test_name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS ${test_name} ${fixture})
endforeach()

# The long path-traced Cornell reference the SPPM tests compare with, made
# once per ctest run by the program itself (tests/test_sppm_cornell.cpp).
add_test(NAME CornellReference32
  COMMAND photonshoot render ${CMAKE_SOURCE_DIR}/scenes/cornell.gltf --method pt --spp 2048 --width 32 --height 32
          --max-depth 16 --seed 99 --quiet --out ${CMAKE_BINARY_DIR}/test-data/cornell_pt_32.exr)
set_tests_properties(CornellReference32 PROPERTIES FIXTURES_SETUP cornell_reference)

# Every #include of src/ runs down the layers of notes/design.md ("Layers").
add_test(NAME IncludeOrder COMMAND bash ${CMAKE_SOURCE_DIR}/tests/include_order.sh ${CMAKE_SOURCE_DIR})

# The experiment tables' logic (summarize.sh, sweep_summary.sh) on made-up runs
# with answers known by hand; no renderer, about a second.
add_test(NAME ExperimentTables COMMAND bash ${CMAKE_SOURCE_DIR}/tests/experiments/summary_check.sh)

# compare's test of two sets of runs on renders, through the program: the
# short versions of tests/experiments/compare_sets.sh (30 pairs of sets of
# one procedure for ups, rapt and ours; three differences it must see).
# One render at a time: ctest runs two tests at once.
add_test(NAME CompareSetsFalseAlarms COMMAND bash ${CMAKE_SOURCE_DIR}/tests/experiments/compare_sets.sh
         quick-false-alarms ${CMAKE_BINARY_DIR}/test-data/compare-sets-false-alarms)
add_test(NAME CompareSetsPower COMMAND bash ${CMAKE_SOURCE_DIR}/tests/experiments/compare_sets.sh
         quick-power ${CMAKE_BINARY_DIR}/test-data/compare-sets-power)
set_tests_properties(CompareSetsFalseAlarms CompareSetsPower PROPERTIES TIMEOUT 300
                     ENVIRONMENT "PHOTONSHOOT=$<TARGET_FILE:photonshoot>;JOBS=1")

# No tracked file outside notes/results/ names a path outside the repository.
add_test(NAME StandaloneCheck COMMAND bash ${CMAKE_SOURCE_DIR}/tests/standalone_check.sh ${CMAKE_SOURCE_DIR})

# The golden runs' stage outputs against their committed hashes
# (tests/golden/, notes/formats.md "Golden runs"; make golden rewrites them).
add_test(NAME GoldenRuns COMMAND bash ${CMAKE_SOURCE_DIR}/tests/golden/check_golden.sh ${CMAKE_BINARY_DIR})
set_tests_properties(GoldenRuns PROPERTIES TIMEOUT 300)
# The same runs on the plain tier (--plain): the same hashes, bit for bit.
add_test(NAME GoldenRunsPlain COMMAND bash ${CMAKE_SOURCE_DIR}/tests/golden/check_golden.sh ${CMAKE_BINARY_DIR} --plain)
set_tests_properties(GoldenRunsPlain PROPERTIES TIMEOUT 300)

# The conformance set (tests/conformance/, notes/formats.md "Conformance
# set"): its runs into test-data/conformance, their hashes against the
# committed ones (make conformance rewrites them), and test_conformance's
# coverage of every branch, read from the same runs.
add_test(NAME ConformanceRuns
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/conformance/run_conformance.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/test-data/conformance)
set_tests_properties(ConformanceRuns PROPERTIES FIXTURES_SETUP conformance_runs TIMEOUT 120)
add_test(NAME ConformanceHashes
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/conformance/check_conformance.sh ${CMAKE_BINARY_DIR}/test-data/conformance)
set_tests_properties(ConformanceHashes PROPERTIES FIXTURES_REQUIRED conformance_runs)

# Tools for the tests' scripts (tests/pixel_hashes.sh, tests/golden/): never run by ctest.
add_executable(pixel_hash tests/tools/pixel_hash.cpp)
target_link_libraries(pixel_hash PRIVATE photonshoot_core)

# The bias measurement's tools (tests/experiments/sppm_bias.sh, make
# sppm-bias): the thin-gap scene and the per-region comparison. Never run by ctest.
add_executable(thin_gap_scene tests/experiments/thin_gap_scene.cpp)
target_include_directories(thin_gap_scene PRIVATE ${CMAKE_SOURCE_DIR}/scenes)
target_link_libraries(thin_gap_scene PRIVATE photonshoot_core)
add_executable(region_bias tests/tools/region_bias.cpp)
target_link_libraries(region_bias PRIVATE photonshoot_core)
# The per-pixel variance over seeds, binned by ours' maps (issue 27,
# tests/experiments/variance_mechanism.sh, make experiments-mechanism). Never run by ctest.
add_executable(variance_bins tests/tools/variance_bins.cpp)
target_link_libraries(variance_bins PRIVATE photonshoot_core)

# Benchmarks (make bench): built here, never run by ctest.
file(GLOB PHOTONSHOOT_BENCHES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/bench/bench_*.cpp)
foreach(bench_source ${PHOTONSHOOT_BENCHES})
  get_filename_component(bench_name ${bench_source} NAME_WE)
  add_executable(${bench_name} ${bench_source})
  target_link_libraries(${bench_name} PRIVATE photonshoot_core)
  target_compile_definitions(${bench_name} PRIVATE PHOTONSHOOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()
# Issue 13's comparison with Embree 3, only where Debian's libembree-dev is
# installed, and only on request (make bench builds it): never part of the
# build or of make test.
find_package(embree 3 QUIET)
if(embree_FOUND)
  add_executable(bench_embree EXCLUDE_FROM_ALL tests/bench/embree/bench_embree.cpp)
  target_link_libraries(bench_embree PRIVATE photonshoot_core embree)
endif()
