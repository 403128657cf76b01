find_package(GTest REQUIRED)
# Test files keep their helpers in anonymous namespaces with common names: not
# batched into unity sources (CMAKE_UNITY_BUILD, used by the CI's sanitizer build).
set(CMAKE_UNITY_BUILD OFF)

# Sanitizer builds run several times slower: the long tests' time limits scale.
if(MOTIONGEN_SANITIZE)
  set(MOTIONGEN_TIMEOUT_SCALE 5)
else()
  set(MOTIONGEN_TIMEOUT_SCALE 1)
endif()
include(GoogleTest)

# A small support library: access to the shared data (../shared/mocap).
add_library(motiongen_test_support STATIC support/test_data.cpp)
target_include_directories(motiongen_test_support PUBLIC ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(motiongen_test_support PUBLIC motiongen_mocap)
target_compile_definitions(motiongen_test_support PRIVATE MOTIONGEN_DATA_DIR="${MOTIONGEN_DATA_DIR}")

# One gtest binary per source folder (tests mirror src/: FOLDER/NAME_test.cpp
# for src/FOLDER/NAME.cpp), label "unit". PATTERN: the files of the folder
# that go into this binary (default FOLDER/*_test.cpp).
function(motiongen_tests name)
  cmake_parse_arguments(T "" "TIMEOUT;PATTERN" "LIBS;EXCLUDE" ${ARGN})
  if(NOT T_PATTERN)
    set(T_PATTERN ${name}/*_test.cpp)
  endif()
  file(GLOB sources CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${T_PATTERN})
  foreach(pattern IN LISTS T_EXCLUDE)
    list(FILTER sources EXCLUDE REGEX "${pattern}")
  endforeach()
  if(NOT sources)
    return()
  endif()
  add_executable(${name}_tests ${sources})
  target_include_directories(${name}_tests PRIVATE ${MOTIONGEN_PRIVATE_DIR})
  target_link_libraries(${name}_tests PRIVATE ${T_LIBS} motiongen_test_support nlohmann_json::nlohmann_json
                                              GTest::gtest GTest::gtest_main)
  target_compile_options(${name}_tests PRIVATE ${MOTIONGEN_WARNINGS})
  target_compile_definitions(${name}_tests PRIVATE MOTIONGEN_DATA_DIR="${MOTIONGEN_DATA_DIR}"
                                                   MOTIONGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 60)
  endif()
  gtest_discover_tests(${name}_tests TEST_PREFIX "${name}." PROPERTIES LABELS "unit" DISCOVERY_TIMEOUT ${T_TIMEOUT})
endfunction()

motiongen_tests(mocap LIBS motiongen_mocap)
motiongen_tests(retarget LIBS motiongen_retarget)
if(TARGET motiongen_gltf)
  find_package(TinyGLTF REQUIRED)  # the tests read the files back
  motiongen_tests(gltf LIBS motiongen_gltf TinyGLTF::TinyGLTF)
  motiongen_tests(render LIBS motiongen_render PkgConfig::GD)
  motiongen_tests(scene LIBS motiongen_scene motiongen_gltf)
endif()
motiongen_tests(features LIBS motiongen_features)
motiongen_tests(dtw LIBS motiongen_dtw)
# The lane kernel's AVX2 path (taken on CPUs without AVX-512), forced here.
add_test(NAME dtw.Avx2Path COMMAND dtw_tests --gtest_filter=*Lane*:*Batch*)
set_tests_properties(dtw.Avx2Path PROPERTIES LABELS "unit" ENVIRONMENT "MOTIONGEN_DTW_AVX2=1")
motiongen_tests(discriminator LIBS motiongen_discriminator)
if(MOTIONGEN_WITH_GENERATOR)
  motiongen_tests(generator LIBS motiongen_generator TIMEOUT 120)
  if(MOTIONGEN_BUILD_CLI)  # the data-parallel tests run the executable's ranks
    target_compile_definitions(generator_tests PRIVATE MOTIONGEN_CLI="$<TARGET_FILE:motiongen>")
    add_dependencies(generator_tests motiongen motiongen_torch_commands)
  endif()
endif()
motiongen_tests(data LIBS motiongen_data PkgConfig::HTTPLIB)
# eval/: the torch-free protocols in one binary, the generator's in another.
motiongen_tests(recognition LIBS motiongen_recognition Eigen3::Eigen nlohmann_json::nlohmann_json)
motiongen_tests(eval LIBS motiongen_eval EXCLUDE "/generator_")
if(MOTIONGEN_WITH_GENERATOR)
  motiongen_tests(eval_generator LIBS motiongen_eval_generator PATTERN eval/generator_*_test.cpp TIMEOUT 120)
  motiongen_tests(pipeline LIBS motiongen_pipeline TIMEOUT 120)
endif()
motiongen_tests(reproduce LIBS motiongen_reproduce TIMEOUT 120)

# Without the shared data, the command-line tests that read it are reported
# as skipped (exit 77) with the reason, instead of failing: those whose
# arguments name the data folder or the fixtures made from it. (The gtests
# skip themselves: MOTIONGEN_REQUIRE_DATA in support/test_data.h.) Without
# the generator (MOTIONGEN_WITH_GENERATOR=OFF), so are the tests of the
# commands that need it.
set(MOTIONGEN_TORCH_CLI_TESTS
    "^cli[.](train_one_style|generator_|generate_|repair|run_|eval_generator_|benchmark_cmu_mocap_(model|reuse|given|not_a|missing|dct|curve|select$)|reproduce_|crash_)")
if(NOT EXISTS ${MOTIONGEN_DATA_DIR}/MANIFEST.tsv)
  set(MOTIONGEN_NO_DATA_REASON "needs the shared mocap data: no MANIFEST.tsv in ${MOTIONGEN_DATA_DIR} (-DMOTIONGEN_DATA_DIR=...)")
  message(STATUS "Tests that read the shared data are reported as skipped: ${MOTIONGEN_NO_DATA_REASON}")
endif()
if(MOTIONGEN_NO_DATA_REASON OR NOT MOTIONGEN_WITH_GENERATOR)
  function(add_test)
    cmake_parse_arguments(A "" "NAME" "" ${ARGN})
    set(reason "")
    if(MOTIONGEN_NO_DATA_REASON)
      string(FIND "${ARGN}" "${MOTIONGEN_DATA_DIR}" at_data)
      string(FIND "${ARGN}" "${CMAKE_CURRENT_BINARY_DIR}/fixtures" at_fixtures)
      if(at_data GREATER -1 OR at_fixtures GREATER -1)
        set(reason "${MOTIONGEN_NO_DATA_REASON}")
      endif()
    endif()
    if(NOT MOTIONGEN_WITH_GENERATOR AND A_NAME MATCHES "${MOTIONGEN_TORCH_CLI_TESTS}")
      set(reason "needs the generator (built with MOTIONGEN_WITH_GENERATOR=OFF)")
    endif()
    if(A_NAME AND reason)
      _add_test(NAME ${A_NAME} COMMAND sh -c "echo 'skipped: ${reason}'; exit 77")
      set_property(TEST ${A_NAME} PROPERTY SKIP_RETURN_CODE 77)
    else()
      _add_test(${ARGN})
    endif()
  endfunction()
endif()

add_subdirectory(cli)
add_subdirectory(interop)

# The Python package (tests/python, pytest), label "python": one CTest test per file.
if(TARGET motiongen_python_core)
  set(python_suites clip discriminator)
  if(TARGET motiongen_python_generator)
    list(APPEND python_suites generator example)
  endif()
  foreach(suite IN LISTS python_suites)
    add_test(NAME python.${suite}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${suite}.py)
    set_tests_properties(python.${suite} PROPERTIES LABELS "python" TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MOTIONGEN_CLI=$<TARGET_FILE:motiongen>;MOTIONGEN_DATA_DIR=${MOTIONGEN_DATA_DIR};MOTIONGEN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()

# find_package(motiongen) from an installed prefix, label "install".
set(consumer_args "")
if(MOTIONGEN_SANITIZE STREQUAL "address")
  set(consumer_args "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined")
elseif(MOTIONGEN_SANITIZE STREQUAL "thread")
  set(consumer_args "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread" "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}")
endif()
add_test(NAME install.find_package
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer ${CMAKE_CURRENT_BINARY_DIR}/install_work ${consumer_args})
set_tests_properties(install.find_package PROPERTIES LABELS "install" TIMEOUT 300)
