# --- features: per-frame features and normalisation ---
motiongen_library(motiongen_features SOURCES features.cpp PUBLIC motiongen_mocap)
