// Fiducial decals: ArUco markers (OpenCV's DICT_4X4_50) as the renderer's cell grids.
#include <opencv2/aruco.hpp>

#include "auriga_trailers/camera/scene.h"
#include "checks.h"

namespace auriga_trailers {
namespace camera {

std::shared_ptr<const Decal> markerDecal(const MarkerConfig& marker) {
  if (!marker.present) throw CameraError("markerDecal: the trailer has no marker");
  if (marker.id < 0 || marker.id > 49) detail::fail("marker.id", marker.id, "in [0, 49]");
  detail::requirePositive("marker.size", marker.size);
  constexpr int kCells = 6;  // 4 x 4 bits and a one-cell black border
  const cv::Ptr<cv::aruco::Dictionary> dict =
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  cv::Mat img;
  cv::aruco::drawMarker(dict, marker.id, kCells, img, 1);
  auto d = std::make_shared<Decal>();
  d->cells_per_side = kCells;
  d->cells.resize(kCells * kCells);
  for (int r = 0; r < kCells; ++r)
    for (int c = 0; c < kCells; ++c) d->cells[r * kCells + c] = img.at<std::uint8_t>(r, c);
  d->size = marker.size;
  d->margin = marker.size / kCells;
  d->x = marker.x;
  d->y = marker.y;
  d->z = marker.z;
  d->yaw = marker.yaw;
  return d;
}

std::vector<std::shared_ptr<const Decal>> vehicleDecals(const VehicleConfig& config) {
  std::vector<std::shared_ptr<const Decal>> out(config.numTrailers() + 1);
  for (std::size_t i = 0; i < config.numTrailers(); ++i)
    if (config.trailers[i].marker.present) out[i + 1] = markerDecal(config.trailers[i].marker);
  return out;
}

}  // namespace camera
}  // namespace auriga_trailers
