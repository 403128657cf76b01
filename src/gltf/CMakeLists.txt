# --- gltf: glTF 2.0 output through tinygltf (Debian libtinygltf-dev; mocap below it) ---
find_package(TinyGLTF REQUIRED)
motiongen_library(motiongen_gltf SOURCES gltf_writer.cpp PUBLIC motiongen_mocap PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
