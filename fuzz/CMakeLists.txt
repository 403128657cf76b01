# libFuzzer targets, one per parser: configure with
#   CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DMOTIONGEN_FUZZ=ON
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MOTIONGEN_FUZZ needs clang (CXX=clang++)")
endif()
set(FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g -O1)
foreach(lib motiongen_mocap motiongen_retarget motiongen_dtw motiongen_features motiongen_discriminator motiongen_generator_file)
  target_compile_options(${lib} PRIVATE ${FUZZ_FLAGS})
endforeach()
# target:library
foreach(pair fuzz_asf:motiongen_mocap fuzz_amc:motiongen_mocap fuzz_bvh:motiongen_mocap fuzz_manifest:motiongen_mocap
             fuzz_discriminator_model:motiongen_discriminator fuzz_generator_model:motiongen_generator_file
             fuzz_rig_map:motiongen_retarget)
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 target)
  list(GET pair 1 lib)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE ${FUZZ_FLAGS} ${MOTIONGEN_WARNINGS})
  target_include_directories(${target} PRIVATE ${MOTIONGEN_PRIVATE_DIR})
  target_link_libraries(${target} PRIVATE ${lib})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
