# Interop with a real client: headless Blender (Debian `blender`), label "interop".
add_executable(blender_check blender_check.cpp)
target_link_libraries(blender_check PRIVATE motiongen_mocap nlohmann_json::nlohmann_json)
target_compile_options(blender_check PRIVATE ${MOTIONGEN_WARNINGS})

find_program(BLENDER_EXECUTABLE blender)
if(BLENDER_EXECUTABLE)
  add_test(NAME interop.blender_bvh
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blender_interop.sh $<TARGET_FILE:motiongen>
                   $<TARGET_FILE:blender_check> ${MOTIONGEN_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/blender_work)
  set_tests_properties(interop.blender_bvh PROPERTIES LABELS "interop" TIMEOUT 300)
  add_test(NAME interop.rig_in_rig_out
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rig_interop.sh $<TARGET_FILE:motiongen> ${MOTIONGEN_DATA_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/rig_work)
  set_tests_properties(interop.rig_in_rig_out PROPERTIES LABELS "interop" TIMEOUT 300)
  add_test(NAME interop.blender_gltf
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blender_gltf.sh $<TARGET_FILE:motiongen> ${MOTIONGEN_DATA_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/gltf_work)
  set_tests_properties(interop.blender_gltf PROPERTIES LABELS "interop" TIMEOUT 300)
  add_test(NAME interop.blender_fbx_gltf_in
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blender_scene.sh $<TARGET_FILE:motiongen> ${MOTIONGEN_DATA_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/scene_work)
  set_tests_properties(interop.blender_fbx_gltf_in PROPERTIES LABELS "interop" TIMEOUT 300)
else()
  message(WARNING "blender not found: the interop test is not registered (run scripts/setup.sh)")
endif()

# three.js (the viewer's copy from npm, run under Node) loading our glTF, label "interop".
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE AND EXISTS ${PROJECT_SOURCE_DIR}/web/node_modules/three/build/three.module.js)
  add_test(NAME interop.three_gltf
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/three_gltf.sh $<TARGET_FILE:motiongen> ${PROJECT_SOURCE_DIR}/web
                   ${MOTIONGEN_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/three_work)
  set_tests_properties(interop.three_gltf PROPERTIES LABELS "interop" TIMEOUT 300)
else()
  message(WARNING "node or web/node_modules/three missing: interop.three_gltf is not registered (run scripts/setup.sh)")
endif()
