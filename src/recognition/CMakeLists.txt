# --- recognition: methods beside the paper's voter (k-NN DTW, MiniRocket), one
# rejection rule for all, model selection by inner cross-validation ---
motiongen_library(motiongen_recognition
  SOURCES minirocket.cpp ridge.cpp method.cpp voter_method.cpp knn_dtw.cpp minirocket_method.cpp limits.cpp selection.cpp
          method_io.cpp recognizer.cpp recognizer_io.cpp
  PUBLIC motiongen_discriminator
  PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)
