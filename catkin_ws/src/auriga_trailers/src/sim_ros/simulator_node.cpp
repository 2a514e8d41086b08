// simulator_node: a nodelet loader of auriga_trailers/Simulator (same code as in a manager).
#include <nodelet/loader.h>
#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "simulator");
  nodelet::Loader loader;
  nodelet::M_string remap(ros::names::getRemappings());
  nodelet::V_string nargv{"--standalone"};  // the nodelet may end this process (duration)
  bool ok = false;
  try {
    ok = loader.load(ros::this_node::getName(), "auriga_trailers/Simulator", remap, nargv);
  } catch (const std::exception& e) {
    ROS_FATAL("simulator: %s", e.what());
  }
  if (!ok) {
    ROS_FATAL("simulator: the nodelet failed to start (see the message above)");
    return 1;
  }
  ros::spin();
  return 0;
}
