# --- generator file: settings and the model file, without torch (the fuzz and torch-free builds have only this) ---
motiongen_library(motiongen_generator_file
  SOURCES settings.cpp model_file.cpp
  PUBLIC motiongen_mocap
  PRIVATE nlohmann_json::nlohmann_json)
if(MOTIONGEN_FUZZ OR NOT MOTIONGEN_WITH_GENERATOR)
  return()
endif()

# --- generator: the BOGRU on libtorch (the only place torch lives) ---
motiongen_library(motiongen_generator
  SOURCES features.cpp net.cpp dct.cpp fast_dct.cpp fast_gru.cpp weight_averaging.cpp checkpoint.cpp training.cpp
          rollout.cpp model_io.cpp sequence.cpp bench_probes.cpp fast_kernels.cpp
  PUBLIC motiongen_features motiongen_generator_file
  PRIVATE ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)
