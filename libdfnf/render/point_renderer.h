#pragma once
/// \file
/// Headless pictures of point clouds: each point is a shaded disc (splat) seen by a fixed
/// orthographic camera, with a z-buffer, drawn on a render/canvas.h raster. Normals are
/// unoriented, so shading is two-sided: brightness = ambient + diffuse·|n·l| + a little
/// specular. Every panel of a figure shares one View, so the panels line up.
#include <vector>

#include "render/canvas.h"
#include "core/types.h"

namespace dfnf {

/// An orthographic camera: `axes` rows are the screen's right, up and toward-the-viewer
/// directions; the square of half-width `half_extent` about `center` fills the image.
struct View {
  Vec3 center = Vec3::Zero();
  Mat3 axes = Mat3::Identity();
  double half_extent = 1;
};

/// A view that frames `points` (their bounding box, with a 5 % margin) seen from direction
/// `from` (toward the viewer), with `up` kept vertical on screen.
View frame_points(const Points& points, const Vec3& from = Vec3(1.0, 0.8, 1.4), const Vec3& up = Vec3::UnitY());

struct RenderParams {
  int width = 480, height = 480;
  double splat_radius = 0;  ///< pixels; 0 = from the points' average spacing
  Rgb background{255, 255, 255};
  Vec3 light = Vec3(0.3, 0.5, 1.0);  ///< in screen axes (right, up, toward the viewer)
};

/// `colors`: one per point, or empty for a uniform grey. `normals`: one per point, or empty for
/// flat (unshaded) splats. Throws dfnf::Error when the sizes differ.
Canvas render_points(const Points& points, const Normals& normals, const std::vector<Rgb>& colors, const View& view,
                     const RenderParams& params = {});

}  // namespace dfnf
