cmake_minimum_required(VERSION 3.16)
project(auriga_bringup)

# The vehicle's bringup: launch files that combine the packages, the repository's config/
# (exposed through the `config` symlink and installed), the lane-experiment referee and scripts,
# and the integration tests (rostests) of the whole stack.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS
  roscpp nodelet pluginlib std_msgs nav_msgs geometry_msgs sensor_msgs rosgraph_msgs tf2 tf2_ros
  tf2_msgs visualization_msgs auriga_common auriga_trailers adas_haptics laser_odom)

# config -> ../../../config (the repository's top-level config/, where people edit it)
get_filename_component(BRINGUP_CONFIG_DIR "${PROJECT_SOURCE_DIR}/config" REALPATH)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES auriga_bringup_core auriga_bringup_campaign
  CATKIN_DEPENDS roscpp nodelet std_msgs nav_msgs auriga_common auriga_trailers adas_haptics
    laser_odom
)

include_directories(include ${catkin_INCLUDE_DIRS})

# --- ROS-free core: the lane-experiment referee ---------------------------------------------------
add_library(auriga_bringup_core src/experiment_monitor.cpp)
target_link_libraries(auriga_bringup_core adas_haptics_core)

# --- ROS-free validation campaign: one drive in-process (simulator core, wheel, driver, ADAS core) --
# It needs adas_haptics' ADAS core and auriga_trailers' simulator core, so it lives here, above both.
add_library(auriga_bringup_campaign src/campaign_drive.cpp)
target_link_libraries(auriga_bringup_campaign auriga_bringup_core adas_haptics_core
  auriga_trailers_sim)
add_executable(campaign_drive src/campaign_drive_main.cpp)
target_link_libraries(campaign_drive auriga_bringup_campaign)

# --- nodelets (nodelet_plugins.xml) -----------------------------------------------------------------
add_library(auriga_bringup_nodelets src/nodelets/experiment_monitor_nodelet.cpp)
target_link_libraries(auriga_bringup_nodelets auriga_bringup_core ${catkin_LIBRARIES})
add_dependencies(auriga_bringup_nodelets ${catkin_EXPORTED_TARGETS})

# Wheel sample -> /cmd_vel latency, nodelets in one manager against separate processes (make bench)
configure_file(bench/bench_latency.sh ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION}/bench_latency
  COPYONLY FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

# --- install: everything a vehicle computer runs ----------------------------------------------------
install(TARGETS auriga_bringup_core auriga_bringup_nodelets auriga_bringup_campaign campaign_drive
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY ${BRINGUP_CONFIG_DIR}/ DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/config)
catkin_install_python(PROGRAMS scripts/analyze_bag scripts/run_experiments scripts/inspect_overlay
  scripts/campaign
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(PROGRAMS scripts/record_experiment scripts/two_computers.sh scripts/ros_firewall.sh
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# --- integration tests: rostests under simulated time, launch-file checks ----------------------------
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(roslaunch REQUIRED)
  roslaunch_add_file_check(launch)
  # every argument a user can set in the launch and test files has a doc= (one case per package)
  catkin_run_tests_target(launch_docs check launch_docs-check.xml
    COMMAND "${PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/test/check_launch_docs.py --junit=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/launch_docs-check.xml ${PROJECT_SOURCE_DIR}/..")

  # simulator alone: topics, rates, frames, the lockstep, bad files, a recorder at full rate
  add_rostest_gtest(test_simulator_ros test/sim_off_on.test test/test_simulator_ros.cpp)
  target_link_libraries(test_simulator_ros ${catkin_LIBRARIES})
  add_rostest(test/sim_off_off.test DEPENDENCIES test_simulator_ros)
  add_rostest(test/sim_bad_files.test)
  add_rostest(test/sim_lockstep.test)
  add_rostest(test/record_full_rate.test)

  # ADAS, wheel, drivers and dashboard wired together; every nodelet refuses bad configuration
  add_rostest_gtest(test_adas_wiring test/adas_wiring.test test/test_adas_wiring.cpp)
  target_link_libraries(test_adas_wiring ${catkin_LIBRARIES})
  add_dependencies(test_adas_wiring ${catkin_EXPORTED_TARGETS})
  add_rostest_gtest(test_constant_reverse test/sim_constant_reverse_off_off.test
    test/test_constant_reverse.cpp)
  target_link_libraries(test_constant_reverse ${catkin_LIBRARIES})
  add_dependencies(test_constant_reverse ${catkin_EXPORTED_TARGETS})
  add_rostest(test/sim_constant_reverse_off_on.test DEPENDENCIES test_constant_reverse)
  # the same on the lane world's paved ground (8 % yaw slip): the slip compensation's 2 %
  add_rostest(test/sim_constant_reverse_lane_off_off.test DEPENDENCIES test_constant_reverse)
  add_rostest(test/sim_constant_reverse_lane_off_on.test DEPENDENCIES test_constant_reverse)
  add_rostest(test/bad_config.test)
  # hitch angles from the hitch cameras vs the true angles; a stuck draw-wire sensor found by the
  # ADAS's camera cross-check
  add_rostest(test/camera_hitch.test)
  # the reverse lane experiment with the hitch cameras, no fault: accuracy, no false stop
  add_rostest(test/camera_hitch_lane.test)
  # degraded mode (adas.hitch_disagree_action camera): the stuck draw-wire replaced by the camera
  add_rostest(test/camera_hitch_degraded.test)
  # the controls say 70 deg on a 60 deg force-feedback bound (a driver leaning on it): the
  # vehicle keeps moving at g_m; past the wheel's range it stops
  add_rostest_gtest(test_wheel_past_bound test/wheel_past_bound.test test/test_wheel_past_bound.cpp)
  target_link_libraries(test_wheel_past_bound ${catkin_LIBRARIES})
  add_dependencies(test_wheel_past_bound ${catkin_EXPORTED_TARGETS})
  add_rostest_gtest(test_dashboard_cameras test/dashboard_cameras.test test/test_dashboard_cameras.cpp)
  target_link_libraries(test_dashboard_cameras ${catkin_LIBRARIES})
  add_dependencies(test_dashboard_cameras ${catkin_EXPORTED_TARGETS})
  add_rostest_gtest(test_dashboard_path test/dashboard_path.test test/test_dashboard_path.cpp)
  target_link_libraries(test_dashboard_path adas_haptics_dashboard_core ${catkin_LIBRARIES})
  target_compile_definitions(test_dashboard_path PRIVATE CONFIG_DIR="${BRINGUP_CONFIG_DIR}")
  add_dependencies(test_dashboard_path ${catkin_EXPORTED_TARGETS})

  # sensor faults injected by the simulator (test/faults/*.yaml): stop, cause, numbers
  foreach(_fault hitch_stuck hitch_nan hitch_out_of_range hitch_dropout odom_scan_dropout)
    add_rostest(test/fault_${_fault}.test)
  endforeach()

  # laser_odom on bags (node and nodelet), under sensor outages, with bad parameters
  add_rostest_gtest(test_nodelet_bag test/nodelet_bag.test test/test_nodelet_bag.cpp)
  target_link_libraries(test_nodelet_bag laser_odom_ros ${catkin_LIBRARIES})
  add_rostest(test/node_bag.test DEPENDENCIES test_nodelet_bag)
  add_rostest(test/sim_bag.test DEPENDENCIES test_nodelet_bag)
  add_rostest(test/bad_params.test)
  add_rostest_gtest(test_sensor_outages test/sensor_outages.test test/test_sensor_outages.cpp)
  target_link_libraries(test_sensor_outages laser_odom_core ${catkin_LIBRARIES})
  # the real Intel slice as a bag (made at test time by carmen_to_bag) through the live nodelet,
  # at 1x and 4x, against the offline tool on the log itself
  add_rostest_gtest(test_carmen_bag test/carmen_bag.test test/test_carmen_bag.cpp)
  target_link_libraries(test_carmen_bag laser_odom_core ${catkin_LIBRARIES})
  target_compile_definitions(test_carmen_bag PRIVATE OFFLINE="$<TARGET_FILE:offline>")
  add_dependencies(test_carmen_bag offline carmen_to_bag)
  add_rostest(test/carmen_bag_4x.test DEPENDENCIES test_carmen_bag)

  # lane experiments end to end, the bag analysis, RViz inspection of a bag
  foreach(run off_on_reverse off_off_reverse off_off_forward off_on_reverse_unaided)
    add_rostest(test/experiments/${run}.test)
  endforeach()
  add_rostest(test/analyze_bag.test)
  add_rostest(test/inspect.test)

  # one campaign drive in-process (no roscore): spec refusals, failed setups, determinism
  catkin_add_gtest(test_campaign_drive test/test_campaign_drive.cpp)
  target_link_libraries(test_campaign_drive auriga_bringup_campaign)
  target_compile_definitions(test_campaign_drive PRIVATE CONFIG_DIR="${BRINGUP_CONFIG_DIR}")

  # the validation campaign, small (50 drives through a Dask LocalCluster, twice): every drive
  # ran, the same drives give the same results, the figures true today (test/test_campaign.py)
  catkin_run_tests_target(campaign small campaign-small.xml
    COMMAND "${PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/test/test_campaign.py --gtest_output=xml:${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/campaign-small.xml"
    DEPENDENCIES campaign_drive)

  # An aggressive driver reversing both Auriga configurations with assistance and the safety
  # envelope: no hitch within the envelope's 2 deg margin of its limit on the ground truth.
  add_rostest(test/aggressive_reverse_off_off.test)
  add_rostest(test/aggressive_reverse_off_on.test)

  # two_hosts.test (root: network namespaces, veth, tc, nftables) is not registered here: `make
  # test` runs it alone after the others, because it measures stop times on the link.
endif()
