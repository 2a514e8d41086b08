# libFuzzer targets of the ROS-free cores, with AddressSanitizer + UndefinedBehaviorSanitizer.
# Standalone (no catkin): compiles the cores' .cpp files directly. See fuzz/README.md.
#   cmake -S fuzz -B fuzz/build -DCMAKE_CXX_COMPILER=clang++-14 && cmake --build fuzz/build -j2
# or simply scripts/fuzz.sh.
cmake_minimum_required(VERSION 3.16)
if(NOT CMAKE_CXX_COMPILER)
  set(CMAKE_CXX_COMPILER clang++-14)
endif()
project(auriga_fuzz CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang (clang++-14), not ${CMAKE_CXX_COMPILER_ID}")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE None)  # only the flags below
endif()

find_package(yaml-cpp REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)

set(SRC ${CMAKE_CURRENT_SOURCE_DIR}/../catkin_ws/src)
get_filename_component(FUZZ_CONFIG_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../config ABSOLUTE)

# Every translation unit, project code and fuzz target alike, is instrumented.
set(FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g -O1
  -fno-omit-frame-pointer)
add_compile_options(${FUZZ_FLAGS})
add_link_options(-fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)

include_directories(
  ${SRC}/auriga_common/include
  ${SRC}/auriga_trailers/include
  ${SRC}/adas_haptics/include
  ${SRC}/laser_odom/include)
include_directories(SYSTEM ${EIGEN3_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS})

# --- the project's cores, compiled once as object libraries ----------------------------------------
add_library(core_objs OBJECT
  ${SRC}/auriga_common/src/yaml_reader.cpp
  ${SRC}/auriga_trailers/src/vehicle_config.cpp
  ${SRC}/auriga_trailers/src/kinematics.cpp
  ${SRC}/auriga_trailers/src/curvature_limits.cpp
  ${SRC}/auriga_trailers/src/safety_envelope.cpp)
add_library(sim_objs OBJECT
  ${SRC}/auriga_trailers/src/sim/world.cpp
  ${SRC}/auriga_trailers/src/sim/sim_params.cpp)
add_library(adas_objs OBJECT
  ${SRC}/adas_haptics/src/adas_core.cpp
  ${SRC}/adas_haptics/src/wheel_model.cpp
  ${SRC}/adas_haptics/src/driver_model.cpp
  ${SRC}/adas_haptics/src/evdev_wheel.cpp
  ${SRC}/adas_haptics/src/dashboard.cpp
  ${SRC}/adas_haptics/src/keyboard_driver.cpp
  ${SRC}/auriga_trailers/src/camera/camera_model.cpp
  ${SRC}/auriga_trailers/src/camera/scene.cpp
  ${SRC}/auriga_trailers/src/camera/rasterizer.cpp)
add_library(laser_odom_objs OBJECT ${SRC}/laser_odom/src/params.cpp)

# --- the targets -------------------------------------------------------------------------------------
function(fuzz_target name)
  cmake_parse_arguments(F "" "" "OBJECTS;LIBS" ${ARGN})
  set(objs)
  foreach(o ${F_OBJECTS})
    list(APPEND objs $<TARGET_OBJECTS:${o}>)
  endforeach()
  add_executable(${name} ${name}.cpp ${objs})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_compile_definitions(${name} PRIVATE FUZZ_CONFIG_DIR="${FUZZ_CONFIG_DIR}")
  target_link_libraries(${name} PRIVATE yaml-cpp ${F_LIBS})
endfunction()

fuzz_target(fuzz_vehicle_config OBJECTS core_objs)
fuzz_target(fuzz_world OBJECTS core_objs sim_objs)
fuzz_target(fuzz_sim_params OBJECTS core_objs sim_objs)
fuzz_target(fuzz_adas_params OBJECTS core_objs adas_objs LIBS opencv_core opencv_imgproc)
fuzz_target(fuzz_laser_odom_params OBJECTS core_objs laser_odom_objs)
fuzz_target(fuzz_setpoint OBJECTS core_objs)
fuzz_target(fuzz_limits OBJECTS core_objs)
