# A project that uses an installed motiongen through find_package.
cmake_minimum_required(VERSION 3.25)
project(motiongen_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(motiongen 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE motiongen::mocap motiongen::dtw motiongen::discriminator)
