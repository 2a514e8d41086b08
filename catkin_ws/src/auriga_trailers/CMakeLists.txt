cmake_minimum_required(VERSION 3.16)
project(auriga_trailers)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib tf2 tf2_ros geometry_msgs nav_msgs sensor_msgs visualization_msgs
  rosgraph_msgs image_transport tf2_msgs topic_tools auriga_common)
find_package(yaml-cpp REQUIRED)
find_package(benchmark QUIET)

# The repository's config/ directory (symlinks resolved, so that a workspace that links this
# package from elsewhere still finds it).
get_filename_component(AURIGA_PKG_REAL "${PROJECT_SOURCE_DIR}" REALPATH)
get_filename_component(AURIGA_CONFIG_DIR "${AURIGA_PKG_REAL}/../../../config" ABSOLUTE)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES auriga_trailers_core auriga_trailers_sim auriga_trailers_sim_ros
  CATKIN_DEPENDS roscpp nodelet pluginlib tf2 tf2_ros geometry_msgs nav_msgs sensor_msgs
    visualization_msgs rosgraph_msgs image_transport tf2_msgs topic_tools auriga_common
  DEPENDS YAML_CPP
)

# --- ROS-free core: vehicle description, kinematics, curvature limits ---------------------------
add_library(auriga_trailers_core
  src/vehicle_config.cpp
  src/kinematics.cpp
  src/curvature_limits.cpp
)
target_include_directories(auriga_trailers_core PUBLIC include ${auriga_common_INCLUDE_DIRS})
target_link_libraries(auriga_trailers_core PUBLIC yaml-cpp)

add_executable(compute_limits src/compute_limits_main.cpp)
target_link_libraries(compute_limits auriga_trailers_core)

add_executable(identify_lengths src/identify_lengths_main.cpp)
target_link_libraries(identify_lengths auriga_trailers_core)

# --- ROS-free simulation core: world, plant, sensor models, ray caster, URDF generator --------------
add_library(auriga_trailers_sim
  src/sim/world.cpp
  src/sim/ray_caster.cpp
  src/sim/plant.cpp
  src/sim/sensors.cpp
  src/sim/sim_params.cpp
  src/sim/simulation.cpp
  src/sim/urdf.cpp
)
target_include_directories(auriga_trailers_sim PUBLIC include)
target_link_libraries(auriga_trailers_sim PUBLIC auriga_trailers_core yaml-cpp)

# --- thin ROS adapter and the nodelet auriga_trailers/Simulator (+ its node loader) ------------------
add_library(auriga_trailers_sim_ros src/sim_ros/conversions.cpp src/sim_ros/publish_stats.cpp)
target_include_directories(auriga_trailers_sim_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(auriga_trailers_sim_ros PUBLIC auriga_trailers_sim ${catkin_LIBRARIES})
add_dependencies(auriga_trailers_sim_ros ${catkin_EXPORTED_TARGETS})

add_library(auriga_trailers_simulator_nodelet src/sim_ros/simulator_nodelet.cpp)
target_link_libraries(auriga_trailers_simulator_nodelet auriga_trailers_sim_ros ${catkin_LIBRARIES})

add_executable(simulator_node src/sim_ros/simulator_node.cpp)
target_include_directories(simulator_node PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(simulator_node ${catkin_LIBRARIES})

add_executable(make_urdf src/make_urdf_main.cpp)
target_link_libraries(make_urdf auriga_trailers_sim)

install(TARGETS auriga_trailers_core auriga_trailers_sim auriga_trailers_sim_ros
  auriga_trailers_simulator_nodelet simulator_node compute_limits identify_lengths make_urdf
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# --- benchmarks (make bench) -----------------------------------------------------------------------
if(benchmark_FOUND)
  add_executable(bench_kinematics bench/bench_kinematics.cpp)
  target_link_libraries(bench_kinematics auriga_trailers_core benchmark::benchmark)
  target_compile_definitions(bench_kinematics PRIVATE CONFIG_DIR="${AURIGA_CONFIG_DIR}")
  set_target_properties(bench_kinematics PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
  add_executable(bench_sim bench/bench_sim.cpp)
  target_link_libraries(bench_sim auriga_trailers_sim benchmark::benchmark)
  target_compile_definitions(bench_sim PRIVATE CONFIG_DIR="${AURIGA_CONFIG_DIR}")
  set_target_properties(bench_sim PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

# --- tests ---------------------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_vehicle_config test/test_vehicle_config.cpp
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/test)
  target_link_libraries(test_vehicle_config auriga_trailers_core)
  target_compile_definitions(test_vehicle_config PRIVATE
    CONFIG_DIR="${AURIGA_CONFIG_DIR}")

  # every field of every shipped vehicle, world and simulator file mutated: refused and named
  catkin_add_gtest(test_config_mutations test/test_config_mutations.cpp)
  target_link_libraries(test_config_mutations auriga_trailers_sim)
  target_compile_definitions(test_config_mutations PRIVATE CONFIG_DIR="${AURIGA_CONFIG_DIR}")

  catkin_add_gtest(test_kinematics test/test_kinematics.cpp)
  target_link_libraries(test_kinematics auriga_trailers_core)

  catkin_add_gtest(test_sim_core test/test_sim_core.cpp)
  target_link_libraries(test_sim_core auriga_trailers_sim)
  target_compile_definitions(test_sim_core PRIVATE CONFIG_DIR="${AURIGA_CONFIG_DIR}")

  catkin_add_gtest(test_sim_ros_conversions test/test_sim_ros_conversions.cpp)
  target_link_libraries(test_sim_ros_conversions auriga_trailers_sim_ros)
  catkin_add_gtest(test_publish_stats test/test_publish_stats.cpp)
  target_link_libraries(test_publish_stats auriga_trailers_sim_ros)

  catkin_add_gtest(test_curvature_limits test/test_curvature_limits.cpp)
  target_link_libraries(test_curvature_limits auriga_trailers_core)
  target_compile_definitions(test_curvature_limits PRIVATE
    CONFIG_DIR="${AURIGA_CONFIG_DIR}")
endif()

# --- offscreen camera renderer (OpenCV, ROS-free): library auriga_trailers_camera ------------------
option(AURIGA_WITH_CAMERA "Build the camera renderer (camera.cmake) and the simulator's cameras" ON)
if(AURIGA_WITH_CAMERA AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/camera.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/camera.cmake)
  # the simulator's cameras: world -> scene bridge, rendering in the nodelet
  add_library(auriga_trailers_sim_camera src/sim/camera_bridge.cpp)
  target_link_libraries(auriga_trailers_sim_camera PUBLIC auriga_trailers_sim auriga_trailers_camera)
  target_link_libraries(auriga_trailers_simulator_nodelet auriga_trailers_sim_camera)
  target_compile_definitions(auriga_trailers_simulator_nodelet PRIVATE AURIGA_WITH_CAMERA=1)
  if(benchmark_FOUND)
    add_executable(bench_sim_camera bench/bench_sim_camera.cpp)
    target_link_libraries(bench_sim_camera auriga_trailers_sim_camera benchmark::benchmark)
    target_compile_definitions(bench_sim_camera PRIVATE CONFIG_DIR="${AURIGA_CONFIG_DIR}")
    set_target_properties(bench_sim_camera PROPERTIES
      RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
  endif()
  if(CATKIN_ENABLE_TESTING)
    catkin_add_gtest(test_sim_camera test/test_sim_camera.cpp)
    target_link_libraries(test_sim_camera auriga_trailers_sim_camera opencv_imgcodecs)
    target_compile_definitions(test_sim_camera PRIVATE CONFIG_DIR="${AURIGA_CONFIG_DIR}")
  endif()
  install(TARGETS auriga_trailers_sim_camera
    ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
endif()
