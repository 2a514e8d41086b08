cmake_minimum_required(VERSION 3.16)
project(adas_haptics)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib std_msgs geometry_msgs sensor_msgs nav_msgs rosgraph_msgs cv_bridge message_generation
  auriga_trailers auriga_common image_transport tf2_ros diagnostic_updater diagnostic_msgs)
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco)
find_package(Eigen3 REQUIRED)
find_package(benchmark QUIET)

add_message_files(FILES DriverControls.msg DriverInput.msg AdasState.msg WheelBounds.msg)
generate_messages(DEPENDENCIES std_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES adas_haptics_core adas_haptics_camera_hitch adas_haptics_diagnostics
    adas_haptics_dashboard_core
  CATKIN_DEPENDS roscpp nodelet std_msgs geometry_msgs sensor_msgs nav_msgs message_runtime
                 auriga_trailers auriga_common image_transport tf2_ros cv_bridge diagnostic_updater
                 diagnostic_msgs
  DEPENDS OpenCV
)

include_directories(include ${catkin_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# --- ROS-free core ---------------------------------------------------------------------------------
add_library(adas_haptics_core
  src/adas_core.cpp
  src/wheel_model.cpp
  src/evdev_wheel.cpp
  src/driver_model.cpp
)
# ROS-free: the vehicle model, kinematics and worlds of auriga_trailers, yaml-cpp
target_link_libraries(adas_haptics_core auriga_trailers_sim yaml-cpp)

# --- ROS-free: hitch angles from a camera and the ArUco marker on the next trailer -----------------
add_library(adas_haptics_camera_hitch src/camera_hitch.cpp)
target_link_libraries(adas_haptics_camera_hitch auriga_trailers_core Eigen3::Eigen ${OpenCV_LIBS})

# --- ROS adapter: the nodelets' /diagnostics statuses (diagnostic_updater) ---------------------------
add_library(adas_haptics_diagnostics src/wheel_diagnostics.cpp src/adas_diagnostics.cpp
  src/camera_hitch_diagnostics.cpp)
target_link_libraries(adas_haptics_diagnostics adas_haptics_core ${catkin_LIBRARIES})

# --- nodelets --------------------------------------------------------------------------------------
add_library(adas_haptics_nodelets
  src/nodelets/adas_transform_nodelet.cpp
  src/nodelets/haptic_wheel_nodelet.cpp
  src/nodelets/sim_driver_nodelet.cpp
  src/nodelets/image_compressor_nodelet.cpp
  src/nodelets/image_decompressor_nodelet.cpp
  src/nodelets/latency_probe_nodelet.cpp
  src/nodelets/camera_hitch_nodelet.cpp
)
target_link_libraries(adas_haptics_nodelets adas_haptics_core adas_haptics_diagnostics
  adas_haptics_camera_hitch ${catkin_LIBRARIES}
  ${OpenCV_LIBS})
add_dependencies(adas_haptics_nodelets ${PROJECT_NAME}_generate_messages_cpp)

install(TARGETS adas_haptics_core adas_haptics_camera_hitch adas_haptics_diagnostics
  adas_haptics_nodelets
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

# --- benchmarks ------------------------------------------------------------------------------------
if(benchmark_FOUND)
  add_executable(bench_adas bench/bench_adas.cpp)
  target_link_libraries(bench_adas adas_haptics_core benchmark::benchmark)
  target_compile_definitions(bench_adas PRIVATE CONFIG_DIR="${PROJECT_SOURCE_DIR}/../../../config")
  set_target_properties(bench_adas PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})

  add_executable(bench_camera_hitch bench/bench_camera_hitch.cpp)
  target_link_libraries(bench_camera_hitch adas_haptics_camera_hitch auriga_trailers_camera
    benchmark::benchmark)
  target_compile_definitions(bench_camera_hitch PRIVATE CONFIG_DIR="${PROJECT_SOURCE_DIR}/../../../config")
  set_target_properties(bench_camera_hitch PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

# --- tests -----------------------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_adas_core test/test_adas_core.cpp)
  target_link_libraries(test_adas_core adas_haptics_core)
  target_compile_definitions(test_adas_core PRIVATE CONFIG_DIR="${PROJECT_SOURCE_DIR}/../../../config")

  catkin_add_gtest(test_camera_hitch test/test_camera_hitch.cpp)
  target_link_libraries(test_camera_hitch adas_haptics_camera_hitch auriga_trailers_camera
    ${OpenCV_LIBS})
  target_compile_definitions(test_camera_hitch PRIVATE CONFIG_DIR="${PROJECT_SOURCE_DIR}/../../../config")

  catkin_add_gtest(test_wheel test/test_wheel.cpp)
  target_link_libraries(test_wheel adas_haptics_core)
  target_compile_definitions(test_wheel PRIVATE CONFIG_DIR="${PROJECT_SOURCE_DIR}/../../../config"
    EVDEV_DIR="${PROJECT_SOURCE_DIR}/test/evdev")

  catkin_add_gtest(test_adas_diagnostics test/test_adas_diagnostics.cpp)
  target_link_libraries(test_adas_diagnostics adas_haptics_diagnostics adas_haptics_core)
  catkin_add_gtest(test_wheel_diagnostics test/test_wheel_diagnostics.cpp)
  target_link_libraries(test_wheel_diagnostics adas_haptics_diagnostics adas_haptics_core)
  catkin_add_gtest(test_camera_hitch_diagnostics test/test_camera_hitch_diagnostics.cpp)
  target_link_libraries(test_camera_hitch_diagnostics adas_haptics_diagnostics)

  catkin_add_gtest(test_driver_model test/test_driver_model.cpp)
  target_link_libraries(test_driver_model adas_haptics_core)
  target_compile_definitions(test_driver_model PRIVATE CONFIG_DIR="${PROJECT_SOURCE_DIR}/../../../config")
endif()

# --- dashboard and keyboard driver: their own CMake fragment -----------------------------
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dashboard.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/dashboard.cmake)
endif()

# --- negative tests of every parameter file (config/adas): gtest of the loaders, node rostest ------
if(CATKIN_ENABLE_TESTING AND TARGET adas_haptics_dashboard_core)
  catkin_add_gtest(test_adas_config_mutations test/test_adas_config_mutations.cpp)
  target_link_libraries(test_adas_config_mutations adas_haptics_dashboard_core)
  target_compile_definitions(test_adas_config_mutations PRIVATE
    CONFIG_DIR="${ADAS_CONFIG_DIR}")
endif()

add_executable(bench_haptic_jitter bench/bench_haptic_jitter.cpp)
target_link_libraries(bench_haptic_jitter adas_haptics_core)
set_target_properties(bench_haptic_jitter PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})

