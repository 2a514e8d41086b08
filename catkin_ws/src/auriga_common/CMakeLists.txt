cmake_minimum_required(VERSION 3.16)
project(auriga_common)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS roscpp geometry_msgs tf2)
find_package(yaml-cpp REQUIRED)

# ROS-free headers: error.h, units.h, range.h, geometry.h. Library auriga_common_yaml (yaml-cpp):
# yaml_reader.h. ROS adapter headers: ros_params.h (roscpp), ros_geometry.h (tf2, geometry_msgs).
# testing/config_mutations.h (yaml-cpp + gtest): the packages' configuration tests.
catkin_package(
  INCLUDE_DIRS include
  LIBRARIES auriga_common_yaml
  CATKIN_DEPENDS roscpp geometry_msgs tf2
  DEPENDS YAML_CPP)

add_library(auriga_common_yaml src/yaml_reader.cpp)
target_include_directories(auriga_common_yaml PUBLIC include)
target_link_libraries(auriga_common_yaml PUBLIC yaml-cpp)

install(TARGETS auriga_common_yaml
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_units test/test_units.cpp)
  target_include_directories(test_units PRIVATE include)
  catkin_add_gtest(test_geometry test/test_geometry.cpp)
  target_include_directories(test_geometry PRIVATE include)
  catkin_add_gtest(test_ros_geometry test/test_ros_geometry.cpp)
  target_include_directories(test_ros_geometry PRIVATE include ${catkin_INCLUDE_DIRS})
  target_link_libraries(test_ros_geometry ${catkin_LIBRARIES})
  catkin_add_gtest(test_yaml_reader test/test_yaml_reader.cpp)
  target_link_libraries(test_yaml_reader auriga_common_yaml)
endif()
