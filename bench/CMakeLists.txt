add_executable(amc_parse_bench amc_parse_bench.cpp)
target_link_libraries(amc_parse_bench PRIVATE motiongen_mocap)
target_compile_options(amc_parse_bench PRIVATE ${MOTIONGEN_WARNINGS})
target_compile_definitions(amc_parse_bench PRIVATE MOTIONGEN_DATA_DIR="${MOTIONGEN_DATA_DIR}")

add_executable(dtw_bench dtw_bench.cpp)
target_include_directories(dtw_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(dtw_bench PRIVATE motiongen_dtw)
target_compile_options(dtw_bench PRIVATE ${MOTIONGEN_WARNINGS})

add_executable(recognize_bench recognize_bench.cpp)
target_link_libraries(recognize_bench PRIVATE motiongen_recognition motiongen_eval_cmu)
target_compile_options(recognize_bench PRIVATE ${MOTIONGEN_WARNINGS})
target_compile_definitions(recognize_bench PRIVATE MOTIONGEN_DATA_DIR="${MOTIONGEN_DATA_DIR}")

add_executable(generator_bench generator_bench.cpp)
target_include_directories(generator_bench PRIVATE ${CMAKE_SOURCE_DIR}/src)  # the generator's bench probes
target_link_libraries(generator_bench PRIVATE motiongen_generator)
target_compile_options(generator_bench PRIVATE ${MOTIONGEN_WARNINGS})
target_compile_definitions(generator_bench PRIVATE MOTIONGEN_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

add_executable(openset_probe openset_probe.cpp)
target_link_libraries(openset_probe PRIVATE motiongen_discriminator motiongen_eval_cmu)
target_compile_options(openset_probe PRIVATE ${MOTIONGEN_WARNINGS})

add_executable(retarget_bench retarget_bench.cpp)
target_link_libraries(retarget_bench PRIVATE motiongen_retarget)
target_compile_options(retarget_bench PRIVATE ${MOTIONGEN_WARNINGS})
target_compile_definitions(retarget_bench PRIVATE MOTIONGEN_DATA_DIR="${MOTIONGEN_DATA_DIR}")
