cmake_minimum_required(VERSION 3.16)
project(laser_odom)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib sensor_msgs nav_msgs geometry_msgs std_msgs tf2 tf2_ros tf2_msgs rosbag auriga_common
  diagnostic_updater diagnostic_msgs)
find_package(mrpt-slam REQUIRED)
find_package(mrpt-maps REQUIRED)
find_package(mrpt-ros1bridge REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(benchmark QUIET)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES laser_odom_core laser_odom_ros
  CATKIN_DEPENDS roscpp nodelet sensor_msgs nav_msgs geometry_msgs std_msgs tf2 tf2_ros tf2_msgs rosbag
    auriga_common diagnostic_updater diagnostic_msgs
  DEPENDS EIGEN3
)

# --- ROS-free core: ICP odometry, parameters, pose record, CARMEN reader ------------------------
add_library(laser_odom_core
  src/params.cpp
  src/icp_odometry.cpp
  src/pose_recorder.cpp
  src/carmen_reader.cpp
)
target_include_directories(laser_odom_core PUBLIC include ${EIGEN3_INCLUDE_DIR} ${auriga_common_INCLUDE_DIRS})
target_link_libraries(laser_odom_core PUBLIC auriga_common_yaml mrpt::slam mrpt::maps yaml-cpp)

# --- thin ROS adapter (parameters, conversions via mrpt::ros1bridge, messages, /diagnostics) -----
add_library(laser_odom_ros src/ros_adapter.cpp src/diagnostics.cpp)
target_include_directories(laser_odom_ros PUBLIC include ${catkin_INCLUDE_DIRS})
target_link_libraries(laser_odom_ros PUBLIC laser_odom_core mrpt::ros1bridge ${catkin_LIBRARIES})

# --- nodelet laser_odom/IcpOdometry, its standalone loader, the offline runner -----------------
add_library(laser_odom_nodelet src/icp_odometry_nodelet.cpp)
target_link_libraries(laser_odom_nodelet laser_odom_ros ${catkin_LIBRARIES})

add_executable(laser_odom_node src/laser_odom_node.cpp)
target_include_directories(laser_odom_node PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(laser_odom_node ${catkin_LIBRARIES})

add_executable(offline src/offline_main.cpp)
target_link_libraries(offline laser_odom_ros ${catkin_LIBRARIES})

# CARMEN log -> bag (/scan, /odom, /tf, /tf_static), for rosbag play, RViz and the nodelet
add_executable(carmen_to_bag src/carmen_to_bag.cpp)
target_link_libraries(carmen_to_bag laser_odom_ros ${catkin_LIBRARIES})

install(TARGETS laser_odom_core laser_odom_ros laser_odom_nodelet laser_odom_node offline
  carmen_to_bag
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS scripts/evaluate.py scripts/plot_map.py
  scripts/compare_carmen_paths.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

set(LO_CONFIG_DIR ${PROJECT_SOURCE_DIR}/../../../config)
set(LO_SHARED_DATA_DIR ${PROJECT_SOURCE_DIR}/../../../../shared/data)
set(LO_FIXTURE_DIR ${PROJECT_SOURCE_DIR}/../../../bags/fixtures)

# --- synthetic world fixture generator (test support, also used by the benchmark) ---------------
add_executable(make_fixture test/make_fixture.cpp)
target_include_directories(make_fixture PRIVATE test ${catkin_INCLUDE_DIRS})
target_link_libraries(make_fixture laser_odom_ros ${catkin_LIBRARIES})

# --- benchmarks (make bench) -------------------------------------------------------------------------
if(benchmark_FOUND)
  add_executable(bench_icp bench/bench_icp.cpp)
  target_include_directories(bench_icp PRIVATE test)
  target_link_libraries(bench_icp laser_odom_ros benchmark::benchmark ${catkin_LIBRARIES})
  target_compile_definitions(bench_icp PRIVATE FIXTURE_DIR="${LO_FIXTURE_DIR}")
  set_target_properties(bench_icp PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

# --- tests -----------------------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)

  catkin_add_gtest(test_laser_odom_core test/test_core.cpp test/test_params.cpp
    test/test_recorder.cpp test/test_carmen.cpp test/test_ros_adapter.cpp
    test/test_sensor_faults.cpp test/test_sensor_stamps.cpp test/test_diagnostics.cpp)
  target_include_directories(test_laser_odom_core PRIVATE test)
  target_link_libraries(test_laser_odom_core laser_odom_ros)
  target_compile_definitions(test_laser_odom_core PRIVATE
    CONFIG_DIR="${LO_CONFIG_DIR}" SHARED_DATA_DIR="${LO_SHARED_DATA_DIR}")

  # every key of config/laser_odom.yaml mutated: refused and named
  catkin_add_gtest(test_lo_config_mutations test/test_lo_config_mutations.cpp)
  target_link_libraries(test_lo_config_mutations laser_odom_ros)
  target_compile_definitions(test_lo_config_mutations PRIVATE CONFIG_DIR="${LO_CONFIG_DIR}")

  catkin_add_gtest(test_offline test/test_offline.cpp)
  add_dependencies(test_offline offline carmen_to_bag)
  target_compile_definitions(test_offline PRIVATE
    OFFLINE="$<TARGET_FILE:offline>" CARMEN_TO_BAG="$<TARGET_FILE:carmen_to_bag>"
    CONFIG_DIR="${LO_CONFIG_DIR}"
    SHARED_DATA_DIR="${LO_SHARED_DATA_DIR}" FIXTURE_DIR="${LO_FIXTURE_DIR}"
    SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")

endif()
