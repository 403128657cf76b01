# libFuzzer targets, one per parser: configure with
#   CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DMOTIONGEN_FUZZ=ON
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MOTIONGEN_FUZZ needs clang (CXX=clang++)")
endif()
set(FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g -O1)
target_compile_options(motiongen_mocap PRIVATE ${FUZZ_FLAGS})
foreach(target fuzz_asf fuzz_amc fuzz_bvh)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE ${FUZZ_FLAGS} ${MOTIONGEN_WARNINGS})
  target_link_libraries(${target} PRIVATE motiongen_mocap)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
