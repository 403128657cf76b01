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

# What to build. The mocap layer (formats, skeleton, clips, FK), DTW, features
# and the discriminator need only zlib, OpenMP and nlohmann-json; each option
# below adds a floor with its own dependencies. The CLI, tests and benchmarks
# need all of them.
option(MOTIONGEN_WITH_GENERATOR "Build the GRU generator (needs libtorch)" ON)
option(MOTIONGEN_WITH_EVAL "Build the evaluation protocols and baselines (needs libsvm)" ON)
option(MOTIONGEN_WITH_DATA "Build dataset fetching (needs cpp-httplib and OpenSSL)" ON)
option(MOTIONGEN_BUILD_CLI "Build the motiongen command-line tool" ON)
option(MOTIONGEN_BUILD_TESTS "Build the test suite" ON)
option(MOTIONGEN_BUILD_BENCH "Build the benchmarks" ON)
option(MOTIONGEN_WITH_PYTHON "Build the Python package (needs pybind11 and the Python 3 headers)" ON)
option(MOTIONGEN_FUZZ "Build libFuzzer targets (needs clang)" OFF)

# Where the shared real data lives (tests, benchmarks and evaluations read it).
set(MOTIONGEN_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/mocap" CACHE PATH "Folder with MANIFEST.tsv and the mocap files")

# Warnings on our own code; MOTIONGEN_WERROR (on in scripts/test.sh) makes them errors.
option(MOTIONGEN_WERROR "Treat warnings in motiongen's own code as errors" OFF)
set(MOTIONGEN_WARNINGS -Wall -Wextra -Wshadow)
if(MOTIONGEN_WERROR)
  list(APPEND MOTIONGEN_WARNINGS -Werror)
endif()

# Sanitizer builds (scripts/sanitize.sh): "address" is ASan + UBSan, every
# finding fatal; "thread" is TSan and needs clang, whose OpenMP runtime
# (libomp, with its Archer tool) TSan understands -- GCC's libgomp it does not.
set(MOTIONGEN_SANITIZE "" CACHE STRING "Sanitizers to build with: address (ASan + UBSan) or thread (TSan)")
if(MOTIONGEN_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
elseif(MOTIONGEN_SANITIZE STREQUAL "thread")
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MOTIONGEN_SANITIZE=thread needs clang (CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=thread)
elseif(NOT MOTIONGEN_SANITIZE STREQUAL "")
  message(FATAL_ERROR "MOTIONGEN_SANITIZE must be address, thread or empty, not '${MOTIONGEN_SANITIZE}'")
endif()
set(MOTIONGEN_INCLUDE_DIR ${PROJECT_SOURCE_DIR}/include)
set(MOTIONGEN_PRIVATE_DIR ${PROJECT_SOURCE_DIR}/src)

configure_file(src/motiongen_version.h.in ${PROJECT_BINARY_DIR}/generated/motiongen_version.h @ONLY)

# motiongen_library(NAME SOURCES... [PUBLIC deps...] [PRIVATE deps...]): one
# library per floor, public headers from include/, internals from src/.
function(motiongen_library name)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} STATIC ${L_SOURCES})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${MOTIONGEN_INCLUDE_DIR}> $<INSTALL_INTERFACE:include>
                                     PRIVATE ${MOTIONGEN_PRIVATE_DIR})
  target_link_libraries(${name} PUBLIC ${L_PUBLIC} PRIVATE ${L_PRIVATE})
  target_compile_options(${name} PRIVATE ${MOTIONGEN_WARNINGS})
endfunction()

find_package(ZLIB REQUIRED)
add_subdirectory(src/mocap)
add_subdirectory(src/retarget)

find_package(OpenMP REQUIRED)
add_subdirectory(src/dtw)

find_package(nlohmann_json 3 REQUIRED)
add_subdirectory(src/features)
add_subdirectory(src/discriminator)
set(motiongen_installed motiongen_mocap motiongen_retarget motiongen_dtw motiongen_features motiongen_discriminator)

# The fuzz build: the floors above and the generator's torch-free model file.
if(MOTIONGEN_FUZZ)
  add_subdirectory(src/generator)
  add_subdirectory(fuzz)
  return()
endif()

# The generator's settings and model file are torch-free and always built (the
# CLI shows the presets' defaults); the network itself needs libtorch.
if(MOTIONGEN_WITH_GENERATOR)
  find_package(Torch REQUIRED)
endif()
add_subdirectory(src/generator)
list(APPEND motiongen_installed motiongen_generator_file)
if(MOTIONGEN_WITH_GENERATOR)
  list(APPEND motiongen_installed motiongen_generator)
endif()
if(MOTIONGEN_WITH_DATA)
  add_subdirectory(src/data)
endif()
if(MOTIONGEN_WITH_EVAL)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  add_subdirectory(src/recognition)  # methods beside the voter, one rejection rule, model selection
  add_subdirectory(src/eval)
endif()

# The CLI needs eval and data; without the generator it is built without its
# torch commands (they then say so), as the torch-free sanitizer builds use it.
if(MOTIONGEN_WITH_EVAL AND MOTIONGEN_WITH_DATA)
  if(MOTIONGEN_WITH_GENERATOR)
    add_subdirectory(src/pipeline)   # the multi-task pipeline (recognise -> generate)
  endif()
  add_subdirectory(src/gltf)       # glTF 2.0 output (tinygltf)
  add_subdirectory(src/scene)      # FBX / glTF / Collada animation input (assimp)
  add_subdirectory(src/render)     # PNG / GIF pictures of clips (libgd)
  add_subdirectory(src/reproduce)  # the reproduction: plan, job runner, report
  if(MOTIONGEN_BUILD_CLI)
    add_subdirectory(src/cli)
  endif()
  if(MOTIONGEN_WITH_PYTHON)
    add_subdirectory(python)  # import motiongen (PYTHONPATH=build/python)
  endif()
  if(MOTIONGEN_BUILD_TESTS AND MOTIONGEN_BUILD_CLI)
    enable_testing()
    add_subdirectory(tests)
  endif()
  if(MOTIONGEN_BUILD_BENCH AND MOTIONGEN_WITH_GENERATOR)
    add_subdirectory(bench)
  endif()
endif()

include(cmake/install.cmake)
