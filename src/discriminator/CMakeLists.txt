# --- discriminator: templates, crucial joints, recognition, model files ---
motiongen_library(motiongen_discriminator
  SOURCES settings.cpp samples.cpp k_medoids.cpp templates.cpp scoring.cpp packed_templates.cpp crucial_joints.cpp
          calibration.cpp model.cpp train.cpp recognize.cpp recognize_clip.cpp settings_json.cpp model_io.cpp
  PUBLIC motiongen_features motiongen_dtw motiongen_retarget nlohmann_json::nlohmann_json)
