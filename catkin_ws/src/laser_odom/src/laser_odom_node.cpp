// Standalone node: a nodelet loader of laser_odom/IcpOdometry (no second copy of the logic).
// Exits with status 1 when the nodelet refuses its parameters.
#include <nodelet/loader.h>
#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "laser_odom");
  nodelet::Loader loader(false);
  nodelet::M_string remap(ros::names::getRemappings());
  nodelet::V_string nargv;
  if (!loader.load(ros::this_node::getName(), "laser_odom/IcpOdometry", remap, nargv)) {
    ROS_FATAL("laser_odom: the nodelet could not be started (see the message above)");
    return 1;
  }
  ros::spin();
  return 0;
}
