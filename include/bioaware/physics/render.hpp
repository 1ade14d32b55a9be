// MuJoCo's offscreen renderer without a display: an EGL pbuffer-less (surfaceless) OpenGL
// context from Mesa, a camera on the scene, the picture as a PNG (the report's views of the hands).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace bioaware::physics {

struct RenderCamera {
  Eigen::Vector3d lookat_m = Eigen::Vector3d(0, 0.01, 0.03);
  double distance_m = 0.33;
  double azimuth_deg = 135;
  double elevation_deg = -35;
  int width = 640, height = 480;
};

/// Renders the MJCF scene `xml` with the generalized coordinates `qpos` (its nq entries; empty:
/// the model's qpos0) to a PNG file. Returns false with `why` when no OpenGL context can be made
/// (no EGL, no Mesa driver) or MuJoCo's renderer fails; the caller then falls back (three.js).
bool renderPng(const std::string& xml, const std::vector<double>& qpos, const RenderCamera& camera, const std::string& png_path,
               std::string& why);

}  // namespace bioaware::physics
