# --- scene: animated skeletons from FBX, glTF and other scene files through assimp (Debian libassimp-dev; mocap below it) ---
find_package(assimp REQUIRED)
motiongen_library(motiongen_scene SOURCES scene_import.cpp PUBLIC motiongen_mocap PRIVATE assimp::assimp)
