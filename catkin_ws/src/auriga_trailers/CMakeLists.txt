cmake_minimum_required(VERSION 3.16)
project(auriga_trailers)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib tf2 tf2_ros geometry_msgs nav_msgs sensor_msgs visualization_msgs
  rosgraph_msgs image_transport tf2_msgs topic_tools diagnostic_updater diagnostic_msgs
  auriga_common)
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs aruco)
find_package(Eigen3 REQUIRED)
find_package(benchmark QUIET)

# The repository's config/ directory for the tests and benchmarks of the devel space (symlinks
# resolved, so that a workspace that links this package from elsewhere still finds it).
get_filename_component(AURIGA_PKG_REAL "${PROJECT_SOURCE_DIR}" REALPATH)
get_filename_component(AURIGA_CONFIG_DIR "${AURIGA_PKG_REAL}/../../../config" ABSOLUTE)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES auriga_trailers_core auriga_trailers_camera auriga_trailers_sim
    auriga_trailers_sim_camera auriga_trailers_sim_ros
  CATKIN_DEPENDS roscpp nodelet pluginlib tf2 tf2_ros geometry_msgs nav_msgs sensor_msgs
    visualization_msgs rosgraph_msgs image_transport tf2_msgs topic_tools diagnostic_updater
    diagnostic_msgs auriga_common
  DEPENDS YAML_CPP OpenCV
)

# --- ROS-free core: vehicle description, kinematics, curvature limits ---------------------------
add_library(auriga_trailers_core
  src/vehicle_config.cpp
  src/kinematics.cpp
  src/curvature_limits.cpp
  src/safety_envelope.cpp
)
target_include_directories(auriga_trailers_core PUBLIC include ${auriga_common_INCLUDE_DIRS})
target_link_libraries(auriga_trailers_core PUBLIC auriga_common_yaml yaml-cpp)

add_executable(compute_limits src/compute_limits_main.cpp)
target_link_libraries(compute_limits auriga_trailers_core)

add_executable(identify_lengths src/identify_lengths_main.cpp)
target_link_libraries(identify_lengths auriga_trailers_core)

# --- offscreen PTZ camera (ROS-free: OpenCV + Eigen): camera model, scene, rasterizer ------------
add_library(auriga_trailers_camera
  src/camera/camera_model.cpp
  src/camera/scene.cpp
  src/camera/rasterizer.cpp
  src/camera/fiducial.cpp
)
target_include_directories(auriga_trailers_camera PUBLIC include)
target_include_directories(auriga_trailers_camera SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
# vehicleBoxes() takes the core's VehicleConfig.
target_link_libraries(auriga_trailers_camera PUBLIC auriga_trailers_core Eigen3::Eigen
  opencv_core opencv_imgproc opencv_aruco)

# --- ROS-free simulation core: world, plant, sensor models, ray caster, lockstep, URDF -----------
add_library(auriga_trailers_sim
  src/sim/world.cpp
  src/sim/ray_caster.cpp
  src/sim/plant.cpp
  src/sim/sensors.cpp
  src/sim/sim_params.cpp
  src/sim/simulation.cpp
  src/sim/lockstep.cpp
  src/sim/pacing.cpp
  src/sim/urdf.cpp
)
target_include_directories(auriga_trailers_sim PUBLIC include)
target_link_libraries(auriga_trailers_sim PUBLIC auriga_trailers_core yaml-cpp)

# the simulator's cameras: world -> scene, the two PTZ cameras of a run
add_library(auriga_trailers_sim_camera src/sim/camera_bridge.cpp src/sim/camera_rig.cpp)
target_link_libraries(auriga_trailers_sim_camera PUBLIC auriga_trailers_sim auriga_trailers_camera)

add_executable(render_scene src/render_scene_main.cpp)
target_link_libraries(render_scene auriga_trailers_sim_camera opencv_imgcodecs)

add_executable(make_urdf src/make_urdf_main.cpp)
target_link_libraries(make_urdf auriga_trailers_sim)

# --- thin ROS adapter and the nodelet auriga_trailers/Simulator (+ its node loader) ------------------
add_library(auriga_trailers_sim_ros
  src/sim_ros/conversions.cpp
  src/sim_ros/publish_stats.cpp
  src/sim_ros/simulator_params.cpp
  src/sim_ros/ros_graph.cpp
  src/sim_ros/simulator_diagnostics.cpp
)
target_include_directories(auriga_trailers_sim_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(auriga_trailers_sim_ros PUBLIC auriga_trailers_sim_camera ${catkin_LIBRARIES})
add_dependencies(auriga_trailers_sim_ros ${catkin_EXPORTED_TARGETS})

add_library(auriga_trailers_simulator_nodelet src/sim_ros/simulator_nodelet.cpp)
target_link_libraries(auriga_trailers_simulator_nodelet auriga_trailers_sim_ros ${catkin_LIBRARIES})

add_executable(simulator_node src/sim_ros/simulator_node.cpp)
target_include_directories(simulator_node PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(simulator_node ${catkin_LIBRARIES})

install(TARGETS auriga_trailers_core auriga_trailers_camera auriga_trailers_sim
  auriga_trailers_sim_camera auriga_trailers_sim_ros auriga_trailers_simulator_nodelet
  simulator_node compute_limits identify_lengths make_urdf render_scene
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

# --- benchmarks (make bench) -----------------------------------------------------------------------
if(benchmark_FOUND)
  foreach(_bench bench_kinematics:auriga_trailers_core bench_sim:auriga_trailers_sim
      bench_camera:auriga_trailers_sim_camera bench_sim_camera:auriga_trailers_sim_camera)
    string(REPLACE ":" ";" _pair ${_bench})
    list(GET _pair 0 _name)
    list(GET _pair 1 _lib)
    add_executable(${_name} bench/${_name}.cpp)
    target_link_libraries(${_name} ${_lib} benchmark::benchmark)
    target_compile_definitions(${_name} PRIVATE CONFIG_DIR="${AURIGA_CONFIG_DIR}")
    set_target_properties(${_name} PROPERTIES
      RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
  endforeach()
endif()

# --- tests (no roscore) ------------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  # name:library, each test with CONFIG_DIR (the shipped files)
  foreach(_test
      test_vehicle_config:auriga_trailers_core
      test_config_mutations:auriga_trailers_sim
      test_kinematics:auriga_trailers_core
      test_curvature_limits:auriga_trailers_core
      test_safety_envelope:auriga_trailers_core
      test_sim_core:auriga_trailers_sim
      test_lockstep:auriga_trailers_sim
      test_camera_renderer:auriga_trailers_sim_camera
      test_sim_camera:auriga_trailers_sim_camera
      test_sim_ros_conversions:auriga_trailers_sim_ros
      test_publish_stats:auriga_trailers_sim_ros)
    string(REPLACE ":" ";" _pair ${_test})
    list(GET _pair 0 _name)
    list(GET _pair 1 _lib)
    catkin_add_gtest(${_name} test/${_name}.cpp WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/test)
    target_link_libraries(${_name} ${_lib})
    target_compile_definitions(${_name} PRIVATE CONFIG_DIR="${AURIGA_CONFIG_DIR}")
  endforeach()
  target_link_libraries(test_sim_camera opencv_imgcodecs)
endif()
