# --- retarget: skeleton maps and retargeting between a model's ASF and a user's rig (mocap only) ---
motiongen_library(motiongen_retarget SOURCES rig_map.cpp kinematics.cpp retarget.cpp retarget_frames.cpp rig_clip.cpp PUBLIC motiongen_mocap)
