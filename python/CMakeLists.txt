# --- python: the `motiongen` package (pybind11 over the libraries; numpy is its interface) ---
# Built for Debian's system Python (/usr/bin/python3, where python3-numpy lives), not a python3 that comes
# earlier on PATH: pass -DPython3_EXECUTABLE=... to build for another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the motiongen package is built for")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 REQUIRED CONFIG)

set(package_dir ${PROJECT_BINARY_DIR}/python/motiongen)
foreach(file __init__.py __init__.pyi py.typed)
  configure_file(motiongen/${file} ${package_dir}/${file} COPYONLY)
endforeach()

pybind11_add_module(motiongen_python_core NO_EXTRAS src/core_module.cpp src/clip_bindings.cpp src/discriminator_bindings.cpp
                    src/errors.cpp)
target_link_libraries(motiongen_python_core PRIVATE motiongen_recognition motiongen_scene motiongen_gltf motiongen_render nlohmann_json::nlohmann_json)
target_include_directories(motiongen_python_core PRIVATE ${PROJECT_BINARY_DIR}/generated)
set(python_modules motiongen_python_core)
set_target_properties(motiongen_python_core PROPERTIES OUTPUT_NAME _core)

if(TARGET motiongen_pipeline)
  pybind11_add_module(motiongen_python_generator NO_EXTRAS src/generator_module.cpp src/errors.cpp)
  target_link_libraries(motiongen_python_generator PRIVATE motiongen_pipeline motiongen_scene nlohmann_json::nlohmann_json)
  set_target_properties(motiongen_python_generator PROPERTIES OUTPUT_NAME _generator)
  list(APPEND python_modules motiongen_python_generator)
endif()

foreach(target IN LISTS python_modules)
  set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir} UNITY_BUILD OFF)
  target_compile_options(${target} PRIVATE ${MOTIONGEN_WARNINGS})
endforeach()
