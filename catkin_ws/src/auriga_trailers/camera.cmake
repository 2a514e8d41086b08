# Offscreen PTZ camera renderer: ROS-free library auriga_trailers_camera (OpenCV + Eigen), its
# demo `render_scene`, gtest and benchmark. Included at the end of CMakeLists.txt.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Eigen3 REQUIRED)
if(NOT DEFINED AURIGA_CONFIG_DIR)  # normally set by CMakeLists.txt (symlinks resolved)
  get_filename_component(_auriga_pkg_real "${PROJECT_SOURCE_DIR}" REALPATH)
  get_filename_component(AURIGA_CONFIG_DIR "${_auriga_pkg_real}/../../../config" ABSOLUTE)
endif()

add_library(auriga_trailers_camera src/camera_renderer.cpp)
target_include_directories(auriga_trailers_camera PUBLIC include)
target_include_directories(auriga_trailers_camera SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
# vehicleBoxes() takes the core's VehicleConfig; the core is linked for the demo's YAML loading.
target_link_libraries(auriga_trailers_camera PUBLIC auriga_trailers_core Eigen3::Eigen
  opencv_core opencv_imgproc)

add_executable(render_scene src/render_scene_main.cpp)
target_link_libraries(render_scene auriga_trailers_camera opencv_imgcodecs)
target_compile_definitions(render_scene PRIVATE CONFIG_DIR="${AURIGA_CONFIG_DIR}")

install(TARGETS auriga_trailers_camera render_scene
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(benchmark_FOUND)
  add_executable(bench_camera bench/bench_camera.cpp)
  target_link_libraries(bench_camera auriga_trailers_camera benchmark::benchmark)
  target_compile_definitions(bench_camera PRIVATE CONFIG_DIR="${AURIGA_CONFIG_DIR}")
  set_target_properties(bench_camera PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
endif()

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_camera_renderer test/test_camera_renderer.cpp)
  target_link_libraries(test_camera_renderer auriga_trailers_camera)
  target_compile_definitions(test_camera_renderer PRIVATE
    CONFIG_DIR="${AURIGA_CONFIG_DIR}")
endif()
