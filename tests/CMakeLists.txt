find_package(GTest REQUIRED)
include(GoogleTest)

# One gtest binary per source folder; tests mirror src/.
add_executable(mocap_tests
  mocap/amc_test.cpp
  mocap/asf_test.cpp
  mocap/bvh_test.cpp
  mocap/clip_test.cpp
  mocap/convert_test.cpp
  mocap/fk_golden_test.cpp
  mocap/math_test.cpp
  mocap/shared_data_test.cpp
  mocap/text_test.cpp
  support/test_data.cpp)
target_include_directories(mocap_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(mocap_tests PRIVATE motiongen_mocap GTest::gtest GTest::gtest_main)
target_compile_options(mocap_tests PRIVATE ${MOTIONGEN_WARNINGS})
target_compile_definitions(mocap_tests PRIVATE MOTIONGEN_DATA_DIR="${MOTIONGEN_DATA_DIR}"
                                                MOTIONGEN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(mocap_tests TEST_PREFIX "mocap." PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

add_executable(dtw_tests dtw/dtw_test.cpp)
target_include_directories(dtw_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(dtw_tests PRIVATE motiongen_dtw GTest::gtest GTest::gtest_main)
target_compile_options(dtw_tests PRIVATE ${MOTIONGEN_WARNINGS})
gtest_discover_tests(dtw_tests TEST_PREFIX "dtw." PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

add_executable(discriminator_tests discriminator/discriminator_test.cpp support/test_data.cpp)
target_include_directories(discriminator_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(discriminator_tests PRIVATE motiongen_discriminator GTest::gtest GTest::gtest_main)
target_compile_options(discriminator_tests PRIVATE ${MOTIONGEN_WARNINGS})
target_compile_definitions(discriminator_tests PRIVATE MOTIONGEN_DATA_DIR="${MOTIONGEN_DATA_DIR}")
gtest_discover_tests(discriminator_tests TEST_PREFIX "discriminator." PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

add_executable(generator_tests generator/generator_test.cpp support/test_data.cpp)
target_include_directories(generator_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(generator_tests PRIVATE motiongen_generator nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_options(generator_tests PRIVATE ${MOTIONGEN_WARNINGS})
target_compile_definitions(generator_tests PRIVATE MOTIONGEN_DATA_DIR="${MOTIONGEN_DATA_DIR}"
                                                   MOTIONGEN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(generator_tests TEST_PREFIX "generator." PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 120)

add_executable(data_tests data/fetch_test.cpp support/test_data.cpp)
target_include_directories(data_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(data_tests PRIVATE motiongen_data PkgConfig::HTTPLIB GTest::gtest GTest::gtest_main)
target_compile_options(data_tests PRIVATE ${MOTIONGEN_WARNINGS})
target_compile_definitions(data_tests PRIVATE MOTIONGEN_DATA_DIR="${MOTIONGEN_DATA_DIR}")
gtest_discover_tests(data_tests TEST_PREFIX "data." PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

add_executable(eval_tests eval/cmu_mocap_test.cpp support/test_data.cpp)
target_include_directories(eval_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(eval_tests PRIVATE motiongen_eval nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_options(eval_tests PRIVATE ${MOTIONGEN_WARNINGS})
target_compile_definitions(eval_tests PRIVATE MOTIONGEN_DATA_DIR="${MOTIONGEN_DATA_DIR}" MOTIONGEN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(eval_tests TEST_PREFIX "eval." PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT 60)

add_subdirectory(cli)
add_subdirectory(interop)
