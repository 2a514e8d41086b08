cmake_minimum_required(VERSION 3.16)
project(auriga_common)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra -Werror)

find_package(catkin REQUIRED COMPONENTS roscpp)

# Header-only: error.h, units.h (ROS-free); ros_params.h (roscpp); testing/config_mutations.h
# (yaml-cpp + gtest, for the packages' configuration tests).
catkin_package(INCLUDE_DIRS include CATKIN_DEPENDS roscpp)

install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(test_units test/test_units.cpp)
  target_include_directories(test_units PRIVATE include)
endif()
