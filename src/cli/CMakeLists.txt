# --- cli: thin front end ---
find_package(CLI11 REQUIRED)

# The commands that need libtorch, as a module the executable loads on demand
# (so that info, convert and recognize start without loading torch).
if(MOTIONGEN_WITH_GENERATOR)
  add_library(motiongen_torch_commands MODULE torch_commands.cpp torch_train.cpp torch_generate.cpp torch_eval_generator.cpp
                                               torch_benchmark.cpp torch_run.cpp torch_experiments.cpp output.cpp)
  target_include_directories(motiongen_torch_commands PRIVATE ${MOTIONGEN_PRIVATE_DIR})
  target_link_libraries(motiongen_torch_commands PRIVATE motiongen_pipeline motiongen_eval_generator motiongen_eval_cmu motiongen_generator
                                                         motiongen_discriminator motiongen_retarget motiongen_scene
                                                         nlohmann_json::nlohmann_json)
  target_compile_options(motiongen_torch_commands PRIVATE ${MOTIONGEN_WARNINGS})
  set_target_properties(motiongen_torch_commands PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()

add_executable(motiongen
  main.cpp info.cpp convert.cpp export_cmd.cpp render_cmd.cpp retarget_cmd.cpp discriminator_cmd.cpp eval_cmd.cpp generator_cmd.cpp torch_module.cpp data_cmd.cpp launch_cmd.cpp
  view_cmd.cpp reproduce_cmd.cpp recognizer_cmd.cpp output.cpp)
target_link_libraries(motiongen PRIVATE motiongen_reproduce motiongen_recognition motiongen_retarget motiongen_generator_file
                                        motiongen_gltf motiongen_render motiongen_scene)
target_include_directories(motiongen PRIVATE ${MOTIONGEN_PRIVATE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(motiongen PRIVATE motiongen_eval motiongen_data PkgConfig::HTTPLIB nlohmann_json::nlohmann_json
                                        CLI11::CLI11 ${CMAKE_DL_LIBS})
target_compile_definitions(motiongen PRIVATE MOTIONGEN_WEB_DIR="${PROJECT_SOURCE_DIR}/web"
                                            MOTIONGEN_DEFAULT_CMU_SET="${PROJECT_SOURCE_DIR}/data/cmu-default.tsv")
if(MOTIONGEN_WITH_GENERATOR)
  add_dependencies(motiongen motiongen_torch_commands)
  target_compile_definitions(motiongen PRIVATE MOTIONGEN_WITH_GENERATOR=1)
else()
  target_compile_definitions(motiongen PRIVATE MOTIONGEN_WITH_GENERATOR=0)
endif()
target_compile_options(motiongen PRIVATE ${MOTIONGEN_WARNINGS})
set_target_properties(motiongen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
