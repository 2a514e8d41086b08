// Nodelet adas_haptics/ImageCompressor: JPEG copies of a camera for recording and for links that
// cannot carry raw images (Debian has no compressed_image_transport plugin).
//
// Subscribes image (sensor_msgs/Image, bgr8/rgb8/mono8), lazily: only while someone listens.
// Publishes  image/compressed (sensor_msgs/CompressedImage, format "bgr8; jpeg compressed bgr8",
//            as compressed_image_transport writes it), at most ~rate Hz.
// Parameters ~rate [Hz] (default 2), ~quality (JPEG 1..100, default 80), ~scale (0.1..1, default
// 1).
#include <auriga_common/ros_params.h>
#include <cv_bridge/cv_bridge.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/CompressedImage.h>
#include <sensor_msgs/Image.h>

#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <pluginlib/class_list_macros.hpp>
#include <stdexcept>

namespace adas_haptics {

class ImageCompressorNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try {
      auriga_common::ros_params::get(pnh, "rate", rate_);
      auriga_common::ros_params::get(pnh, "quality", quality_);
      auriga_common::ros_params::get(pnh, "scale", scale_);
    } catch (const std::exception& e) {
      NODELET_FATAL("invalid parameters: %s", e.what());
      throw;  // exit non-zero
    }
    if (!(rate_ > 0 && rate_ <= 100) || quality_ < 1 || quality_ > 100 ||
        !(scale_ >= 0.1 && scale_ <= 1)) {
      NODELET_FATAL(
          "invalid parameters: ~rate = %g (0, 100] Hz, ~quality = %d [1, 100], ~scale = %g [0.1, "
          "1]",
          rate_, quality_, scale_);
      throw std::invalid_argument("invalid parameters of the image compressor");  // exit non-zero
    }
    const std::string in = nh.resolveName("image");
    pub_ = nh.advertise<sensor_msgs::CompressedImage>(
        in + "/compressed", 2, [this](const ros::SingleSubscriberPublisher&) { connect(); },
        [this](const ros::SingleSubscriberPublisher&) { connect(); });
    NODELET_INFO("JPEG copies of %s on %s/compressed at <= %.1f Hz, quality %d", in.c_str(),
                 in.c_str(), rate_, quality_);
  }

  void connect() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (pub_.getNumSubscribers() > 0 && !sub_)
      sub_ = getNodeHandle().subscribe("image", 2, &ImageCompressorNodelet::onImage, this);
    else if (pub_.getNumSubscribers() == 0 && sub_)
      sub_.shutdown();
  }

  void onImage(const sensor_msgs::Image::ConstPtr& m) {
    if (!last_.isZero() && (m->header.stamp - last_).toSec() < 1.0 / rate_ - 1e-6) return;
    last_ = m->header.stamp;
    cv_bridge::CvImageConstPtr cv;
    try {
      cv = cv_bridge::toCvShare(m, m->encoding == "mono8" ? "mono8" : "bgr8");
    } catch (const cv_bridge::Exception& e) {
      NODELET_ERROR_THROTTLE(5.0, "cannot convert image (%s): %s", m->encoding.c_str(), e.what());
      return;
    }
    cv::Mat img = cv->image;
    if (scale_ < 1) cv::resize(cv->image, img, cv::Size(), scale_, scale_, cv::INTER_AREA);
    sensor_msgs::CompressedImage out;
    out.header = m->header;
    out.format =
        m->encoding == "mono8" ? "mono8; jpeg compressed mono8" : "bgr8; jpeg compressed bgr8";
    if (!cv::imencode(".jpg", img, out.data, {cv::IMWRITE_JPEG_QUALITY, quality_})) {
      NODELET_ERROR_THROTTLE(5.0, "JPEG encoding failed");
      return;
    }
    pub_.publish(out);
  }

  double rate_ = 2.0, scale_ = 1.0;
  int quality_ = 80;
  ros::Time last_;
  ros::Publisher pub_;
  ros::Subscriber sub_;
  std::mutex mutex_;
};

}  // namespace adas_haptics

PLUGINLIB_EXPORT_CLASS(adas_haptics::ImageCompressorNodelet, nodelet::Nodelet)
