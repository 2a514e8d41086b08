// Nodelet adas_haptics/ImageDecompressor: raw images back from the JPEG copies in a bag, so that
// RViz (which has no compressed plugin in Debian) can show them during playback.
//
// Subscribes image/compressed (sensor_msgs/CompressedImage, JPEG or PNG), lazily.
// Publishes  image (sensor_msgs/Image, bgr8 or mono8).
#include <cv_bridge/cv_bridge.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>

#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <pluginlib/class_list_macros.hpp>

namespace adas_haptics {

class ImageDecompressorNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    auto cb = [this](const ros::SingleSubscriberPublisher&) { connect(); };
    pub_ = nh.advertise<sensor_msgs::Image>("image", 2, cb, cb);
  }

  void connect() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (pub_.getNumSubscribers() > 0 && !sub_)
      sub_ = getNodeHandle().subscribe("image/compressed", 2, &ImageDecompressorNodelet::onImage,
                                       this);
    else if (pub_.getNumSubscribers() == 0 && sub_)
      sub_.shutdown();
  }

  void onImage(const sensor_msgs::CompressedImage::ConstPtr& m) {
    const bool mono = m->format.rfind("mono8", 0) == 0;
    cv::Mat img = cv::imdecode(m->data, mono ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR);
    if (img.empty()) {
      NODELET_ERROR_THROTTLE(5.0, "cannot decode a '%s' image of %zu bytes", m->format.c_str(),
                             m->data.size());
      return;
    }
    pub_.publish(cv_bridge::CvImage(m->header, mono ? "mono8" : "bgr8", img).toImageMsg());
  }

  ros::Publisher pub_;
  ros::Subscriber sub_;
  std::mutex mutex_;
};

}  // namespace adas_haptics

PLUGINLIB_EXPORT_CLASS(adas_haptics::ImageDecompressorNodelet, nodelet::Nodelet)
