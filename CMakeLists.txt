cmake_minimum_required(VERSION 3.25)
project(motiongen VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # static libraries also go into the torch module

option(MOTIONGEN_BUILD_TESTS "Build the test suite" ON)
option(MOTIONGEN_BUILD_BENCH "Build the benchmarks" ON)
option(MOTIONGEN_FUZZ "Build libFuzzer targets (needs clang)" OFF)

# Where the shared real data lives (tests, benchmarks and evaluations read it).
set(MOTIONGEN_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/mocap" CACHE PATH "Folder with MANIFEST.tsv and the mocap files")

set(MOTIONGEN_WARNINGS -Wall -Wextra)

configure_file(src/motiongen_version.h.in ${CMAKE_BINARY_DIR}/generated/motiongen_version.h @ONLY)

# --- mocap: formats, skeleton, clips, forward kinematics (no other floor) ---
add_library(motiongen_mocap
  src/mocap/amc.cpp
  src/mocap/asf.cpp
  src/mocap/bvh.cpp
  src/mocap/clip.cpp
  src/mocap/container.cpp
  src/mocap/convert.cpp
  src/mocap/dataset.cpp
  src/mocap/error.cpp
  src/mocap/expmap_txt.cpp
  src/mocap/fk.cpp
  src/mocap/io.cpp
  src/mocap/manifest.cpp
  src/mocap/math.cpp
  src/mocap/motion_file.cpp
  src/mocap/skeleton.cpp
  src/mocap/text.cpp)
target_include_directories(motiongen_mocap PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(motiongen_mocap PRIVATE ${MOTIONGEN_WARNINGS})
set_target_properties(motiongen_mocap PROPERTIES POSITION_INDEPENDENT_CODE ON)

# --- dtw: dynamic time warping (single pair, paths, SIMD batch) ---
find_package(OpenMP REQUIRED)
add_library(motiongen_dtw src/dtw/dtw.cpp src/dtw/batch.cpp)
target_link_libraries(motiongen_dtw PUBLIC motiongen_mocap OpenMP::OpenMP_CXX)
target_compile_options(motiongen_dtw PRIVATE ${MOTIONGEN_WARNINGS})

find_package(ZLIB REQUIRED)
target_link_libraries(motiongen_mocap PUBLIC ZLIB::ZLIB)

if(NOT MOTIONGEN_FUZZ)
  find_package(nlohmann_json 3 REQUIRED)

  # --- features: per-frame features and normalisation ---
  add_library(motiongen_features src/features/features.cpp)
  target_link_libraries(motiongen_features PUBLIC motiongen_mocap)
  target_compile_options(motiongen_features PRIVATE ${MOTIONGEN_WARNINGS})

  # --- discriminator: templates, crucial joints, recognition, model files ---
  add_library(motiongen_discriminator src/discriminator/discriminator.cpp src/discriminator/model_io.cpp)
  target_link_libraries(motiongen_discriminator PUBLIC motiongen_features motiongen_dtw PRIVATE nlohmann_json::nlohmann_json)
  target_compile_options(motiongen_discriminator PRIVATE ${MOTIONGEN_WARNINGS})

  find_package(CLI11 REQUIRED)

  # --- generator: the BOGRU on libtorch (the only place torch lives) ---
  find_package(Torch REQUIRED)
  add_library(motiongen_generator src/generator/generator.cpp src/generator/fast_gru.cpp src/generator/sequence.cpp)
  target_link_libraries(motiongen_generator PUBLIC motiongen_features PRIVATE ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)
  target_compile_options(motiongen_generator PRIVATE ${MOTIONGEN_WARNINGS})

  # --- data: fetching datasets (cpp-httplib, OpenSSL for SHA-256) ---
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
  find_package(OpenSSL REQUIRED)
  add_library(motiongen_data src/data/fetch.cpp)
  target_link_libraries(motiongen_data PUBLIC motiongen_mocap PRIVATE PkgConfig::HTTPLIB OpenSSL::Crypto OpenSSL::SSL)
  target_compile_options(motiongen_data PRIVATE ${MOTIONGEN_WARNINGS})

  # --- eval: protocols, baselines, reports ---
  find_library(LIBSVM_LIBRARY svm REQUIRED)
  find_path(LIBSVM_INCLUDE libsvm/svm.h REQUIRED)
  # The CMU-Mocap benchmark protocol (no torch: the torch module passes a model in as a predictor).
  add_library(motiongen_eval_cmu src/eval/cmu_mocap.cpp)
  target_link_libraries(motiongen_eval_cmu PUBLIC motiongen_mocap PRIVATE nlohmann_json::nlohmann_json)
  target_compile_options(motiongen_eval_cmu PRIVATE ${MOTIONGEN_WARNINGS})
  add_library(motiongen_eval src/eval/discriminator_eval.cpp src/eval/svm_baseline.cpp src/eval/plots.cpp src/eval/report.cpp)
  target_include_directories(motiongen_eval PRIVATE ${LIBSVM_INCLUDE})
  target_link_libraries(motiongen_eval PUBLIC motiongen_discriminator motiongen_eval_cmu PRIVATE nlohmann_json::nlohmann_json ${LIBSVM_LIBRARY})
  target_compile_options(motiongen_eval PRIVATE ${MOTIONGEN_WARNINGS})
  add_library(motiongen_eval_generator src/eval/generator_eval.cpp src/eval/generator_experiments.cpp)
  target_link_libraries(motiongen_eval_generator PUBLIC motiongen_generator PRIVATE nlohmann_json::nlohmann_json)
  target_compile_options(motiongen_eval_generator PRIVATE ${MOTIONGEN_WARNINGS})

  # The commands that need libtorch, as a module the executable loads on demand.
  add_library(motiongen_torch_commands MODULE src/cli/torch_commands.cpp src/cli/torch_experiments.cpp src/cli/output.cpp)
  target_include_directories(motiongen_torch_commands PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(motiongen_torch_commands PRIVATE motiongen_eval_generator motiongen_eval_cmu motiongen_generator motiongen_discriminator nlohmann_json::nlohmann_json)
  target_compile_options(motiongen_torch_commands PRIVATE ${MOTIONGEN_WARNINGS})
  set_target_properties(motiongen_torch_commands PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

  # --- cli: thin front end ---
  add_executable(motiongen
    src/cli/main.cpp
    src/cli/info.cpp
    src/cli/convert.cpp
    src/cli/discriminator_cmd.cpp
    src/cli/eval_cmd.cpp
    src/cli/generator_cmd.cpp
    src/cli/torch_module.cpp
    src/cli/data_cmd.cpp
    src/cli/view_cmd.cpp
    src/cli/reproduce_cmd.cpp
    src/cli/reproduce_report.cpp
    src/cli/output.cpp)
  target_include_directories(motiongen PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(motiongen PRIVATE motiongen_eval motiongen_data PkgConfig::HTTPLIB nlohmann_json::nlohmann_json CLI11::CLI11 ${CMAKE_DL_LIBS})
  target_compile_definitions(motiongen PRIVATE MOTIONGEN_WEB_DIR="${CMAKE_SOURCE_DIR}/web")
  add_dependencies(motiongen motiongen_torch_commands)
  target_compile_options(motiongen PRIVATE ${MOTIONGEN_WARNINGS})

  if(MOTIONGEN_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
  if(MOTIONGEN_BUILD_BENCH)
    add_subdirectory(bench)
  endif()
else()
  add_subdirectory(fuzz)
endif()
