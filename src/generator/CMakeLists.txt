# --- generator file: settings and the model file, without torch (the fuzz build has only this) ---
motiongen_library(motiongen_generator_file
  SOURCES settings.cpp model_file.cpp
  PUBLIC motiongen_mocap
  PRIVATE nlohmann_json::nlohmann_json)
if(MOTIONGEN_FUZZ)
  return()
endif()

# --- generator: the BOGRU on libtorch (the only place torch lives) ---
motiongen_library(motiongen_generator
  SOURCES features.cpp net.cpp fast_gru.cpp weight_averaging.cpp checkpoint.cpp training.cpp
          rollout.cpp model_io.cpp sequence.cpp bench_probes.cpp
  PUBLIC motiongen_features motiongen_generator_file
  PRIVATE ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)
