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
          rollout.cpp model_io.cpp sequence.cpp bench_probes.cpp fast_kernels.cpp distributed.cpp training_data.cpp streaming.cpp
  PUBLIC motiongen_features motiongen_generator_file
  PRIVATE ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)

# Data-parallel training: torch.distributed's Gloo process group, whose header
# needs Gloo's (Debian libgloo-dev, the version of the libgloo0 libtorch uses).
find_path(MOTIONGEN_GLOO_INCLUDE_DIR gloo/config.h)
if(NOT MOTIONGEN_GLOO_INCLUDE_DIR)
  message(FATAL_ERROR "the Gloo headers (gloo/config.h) are missing: install libgloo-dev (scripts/setup.sh does)")
endif()
set_source_files_properties(distributed.cpp PROPERTIES COMPILE_DEFINITIONS USE_C10D_GLOO SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(motiongen_generator SYSTEM PRIVATE ${MOTIONGEN_GLOO_INCLUDE_DIR})
