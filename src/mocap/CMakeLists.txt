# --- mocap: formats, skeleton, clips, forward kinematics (no other floor) ---
motiongen_library(motiongen_mocap
  SOURCES
    amc.cpp asf.cpp bvh.cpp clip.cpp container.cpp convert.cpp dataset.cpp error.cpp expmap_txt.cpp fk.cpp io.cpp
    gait.cpp foot_skating.cpp manifest.cpp math.cpp motion_file.cpp rotations.cpp arrays.cpp skeleton.cpp text.cpp
  PUBLIC ZLIB::ZLIB)
