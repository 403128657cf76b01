# --- eval: protocols, baselines, reports ---
find_library(LIBSVM_LIBRARY svm REQUIRED)
find_path(LIBSVM_INCLUDE libsvm/svm.h REQUIRED)
# The torch-free protocols: their styles, performers and trials, and the CMU-Mocap benchmark
# (the torch module passes a model in as a predictor).
motiongen_library(motiongen_eval_cmu SOURCES cmu_mocap.cpp cmu_mocap_3d.cpp benchmark_model_settings.cpp protocols.cpp PUBLIC motiongen_mocap PRIVATE nlohmann_json::nlohmann_json)
motiongen_library(motiongen_eval
  SOURCES discriminator_eval.cpp discriminator_protocol.cpp nested_eval.cpp nested_report.cpp svm_baseline.cpp plots.cpp report.cpp repair_baselines.cpp
  PUBLIC motiongen_discriminator motiongen_recognition motiongen_eval_cmu
  PRIVATE motiongen_retarget nlohmann_json::nlohmann_json ${LIBSVM_LIBRARY})
target_include_directories(motiongen_eval PRIVATE ${LIBSVM_INCLUDE})
if(TARGET motiongen_generator)
  motiongen_library(motiongen_eval_generator
    SOURCES generator_eval.cpp generator_experiments.cpp generator_benchmark.cpp benchmark_selection.cpp
    PUBLIC motiongen_generator motiongen_eval
    PRIVATE nlohmann_json::nlohmann_json)
endif()
