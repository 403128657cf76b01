# --- dtw: dynamic time warping (single pair, paths, SIMD batch) ---
motiongen_library(motiongen_dtw SOURCES dtw.cpp batch.cpp PUBLIC motiongen_mocap OpenMP::OpenMP_CXX)
