# --- generator: the BOGRU on libtorch (the only place torch lives) ---
motiongen_library(motiongen_generator
  SOURCES settings.cpp features.cpp net.cpp fast_gru.cpp weight_averaging.cpp checkpoint.cpp training.cpp
          rollout.cpp model_io.cpp sequence.cpp bench_probes.cpp
  PUBLIC motiongen_features
  PRIVATE ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)
