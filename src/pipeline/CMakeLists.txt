# --- pipeline: the paper's Fig. 1, recognise -> generate (torch side) ---
motiongen_library(motiongen_pipeline
  SOURCES pipeline.cpp
  PUBLIC motiongen_generator motiongen_discriminator motiongen_recognition motiongen_retarget
  PRIVATE nlohmann_json::nlohmann_json)
