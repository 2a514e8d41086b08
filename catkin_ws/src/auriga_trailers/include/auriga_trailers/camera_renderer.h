// The offscreen PTZ camera as one include: camera model (camera/camera_model.h), scene
// (camera/scene.h) and rasterizer (camera/rasterizer.h), library auriga_trailers_camera. ROS-free.
#pragma once

#include "auriga_trailers/camera/camera_model.h"
#include "auriga_trailers/camera/camera_types.h"
#include "auriga_trailers/camera/rasterizer.h"
#include "auriga_trailers/camera/scene.h"
