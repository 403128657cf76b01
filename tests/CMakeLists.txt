find_package(GTest REQUIRED)
include(GoogleTest)

# A small support library: access to the shared data (../shared/mocap).
add_library(motiongen_test_support STATIC support/test_data.cpp)
target_include_directories(motiongen_test_support PUBLIC ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(motiongen_test_support PUBLIC motiongen_mocap)
target_compile_definitions(motiongen_test_support PRIVATE MOTIONGEN_DATA_DIR="${MOTIONGEN_DATA_DIR}")

# One gtest binary per source folder (tests mirror src/), label "unit".
function(motiongen_tests name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${name}_tests ${T_SOURCES})
  target_link_libraries(${name}_tests PRIVATE ${T_LIBS} motiongen_test_support nlohmann_json::nlohmann_json
                                              GTest::gtest GTest::gtest_main)
  target_compile_options(${name}_tests PRIVATE ${MOTIONGEN_WARNINGS})
  target_compile_definitions(${name}_tests PRIVATE MOTIONGEN_DATA_DIR="${MOTIONGEN_DATA_DIR}"
                                                   MOTIONGEN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 60)
  endif()
  gtest_discover_tests(${name}_tests TEST_PREFIX "${name}." PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT ${T_TIMEOUT})
endfunction()

motiongen_tests(mocap LIBS motiongen_mocap SOURCES
  mocap/amc_test.cpp mocap/asf_test.cpp mocap/bvh_test.cpp mocap/clip_test.cpp mocap/convert_test.cpp
  mocap/fk_golden_test.cpp mocap/math_test.cpp mocap/shared_data_test.cpp mocap/text_test.cpp)
motiongen_tests(features LIBS motiongen_features SOURCES features/features_test.cpp)
motiongen_tests(dtw LIBS motiongen_dtw SOURCES dtw/dtw_test.cpp)
# The lane kernel's AVX2 path (taken on CPUs without AVX-512), forced here.
add_test(NAME dtw.Avx2Path COMMAND dtw_tests --gtest_filter=*Lane*:*Batch*)
set_tests_properties(dtw.Avx2Path PROPERTIES LABELS "unit" ENVIRONMENT "MOTIONGEN_DTW_AVX2=1")
motiongen_tests(discriminator LIBS motiongen_discriminator SOURCES discriminator/discriminator_test.cpp)
motiongen_tests(generator LIBS motiongen_generator SOURCES generator/generator_test.cpp TIMEOUT 120)
motiongen_tests(data LIBS motiongen_data PkgConfig::HTTPLIB SOURCES data/fetch_test.cpp)
motiongen_tests(eval LIBS motiongen_eval SOURCES eval/cmu_mocap_test.cpp eval/discriminator_eval_test.cpp eval/report_test.cpp)
motiongen_tests(eval_generator LIBS motiongen_eval_generator SOURCES eval/generator_experiments_test.cpp TIMEOUT 120)

add_subdirectory(cli)
add_subdirectory(interop)
