# Dashboard and keyboard driver. Included at the end of CMakeLists.txt.
# ROS-free core adas_haptics_dashboard_core (OpenCV + the camera model), nodelet library
# adas_haptics_dashboard (dashboard_plugins.xml), gtests, rostests, benchmark.
get_filename_component(_adas_pkg_real "${PROJECT_SOURCE_DIR}" REALPATH)
get_filename_component(ADAS_CONFIG_DIR "${_adas_pkg_real}/../../../config" ABSOLUTE)

add_library(adas_haptics_dashboard_core src/dashboard.cpp src/keyboard_driver.cpp)
target_link_libraries(adas_haptics_dashboard_core adas_haptics_core auriga_trailers_camera
  yaml-cpp opencv_core opencv_imgproc)

add_library(adas_haptics_dashboard
  src/nodelets/dashboard_nodelet.cpp
  src/nodelets/keyboard_driver_nodelet.cpp)
target_link_libraries(adas_haptics_dashboard adas_haptics_dashboard_core ${catkin_LIBRARIES}
  ${OpenCV_LIBS})
add_dependencies(adas_haptics_dashboard ${PROJECT_NAME}_generate_messages_cpp)

install(TARGETS adas_haptics_dashboard_core adas_haptics_dashboard
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES dashboard_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})

if(benchmark_FOUND)
  add_executable(bench_dashboard bench/bench_dashboard.cpp)
  target_link_libraries(bench_dashboard adas_haptics_dashboard_core benchmark::benchmark)
  target_compile_definitions(bench_dashboard PRIVATE CONFIG_DIR="${ADAS_CONFIG_DIR}")
  set_target_properties(bench_dashboard PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_dashboard test/test_dashboard.cpp)
  target_link_libraries(test_dashboard adas_haptics_dashboard_core opencv_imgcodecs)
  target_compile_definitions(test_dashboard PRIVATE CONFIG_DIR="${ADAS_CONFIG_DIR}")

  catkin_add_gtest(test_dashboard_inputs test/test_dashboard_inputs.cpp)
  target_link_libraries(test_dashboard_inputs adas_haptics_dashboard_core util)
  target_compile_definitions(test_dashboard_inputs PRIVATE CONFIG_DIR="${ADAS_CONFIG_DIR}")

endif()
