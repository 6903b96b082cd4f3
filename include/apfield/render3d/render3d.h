#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "apfield/core/error.h"
#include "apfield/core/result.h"
#include "apfield/figure/color.h"

namespace apfield {

/// A point in the 3D view's data space: x, y in m, z in the surface's height units.
using Vec3 = Eigen::Vector3d;

/// A height field on a regular grid, drawn as lit, coloured triangles.
struct SurfaceMesh {
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;  ///< the grid's extent, m
  int columns = 2;                                            ///< grid points across, >= 2
  int rows = 2;                                               ///< grid points up, >= 2
  std::vector<double> heights;  ///< row-major from the bottom row, in [z_min, z_max]
  double z_min = 0.0, z_max = 1.0;
  ColorMap map = ColorMap::viridis;  ///< colours by height, z_min to z_max
  int contour_levels = 0;            ///< lines of equal height drawn on the surface
};

/// A polyline in data space, drawn with a width in pixels.
struct Polyline3 {
  std::vector<Vec3> points;
  Color color;
  double width = 2.0;  ///< px
};

/// A round marker in data space, drawn with a diameter in pixels.
struct Marker3 {
  Vec3 position = Vec3::Zero();
  Color color;
  double size = 10.0;  ///< px
};

/// A camera like MATLAB's view(azimuth, elevation): azimuth about the z axis, counterclockwise
/// from the negative y axis; elevation above the x-y plane.
struct Camera {
  double azimuth = -37.5;   ///< degrees (MATLAB's default)
  double elevation = 30.0;  ///< degrees
  bool perspective = false;
};

/// Everything a 3D view draws.
struct Scene3d {
  SurfaceMesh surface;
  std::vector<Polyline3> lines;
  std::vector<Marker3> markers;
  Camera camera;
  double height_scale = 0.45;  ///< drawn height of z_max - z_min, as a fraction of the x-y size
};

/// The largest 3D image rendered, pixels a side.
inline constexpr int kMaxImage3dSide = 4096;

/// A rendered image, 8-bit straight RGBA, rows from the top.
struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;
};

/// Which offscreen OpenGL to use.
enum class GlBackend { automatic, osmesa, egl };

/// Draws the scene offscreen with OpenGL 3.3 core (shaders, vertex buffers, 4x multisampling),
/// through OSMesa or EGL's surfaceless platform, whichever is available (automatic tries OSMesa
/// first). width and height: 16 to kMaxImage3dSide px. Fails as a runtime_failure when there is no
/// OpenGL to be had or the GL fails.
Result<RgbaImage, Error> render_scene(const Scene3d& scene, int width, int height,
                                      GlBackend backend = GlBackend::automatic);

/// Where a data point lands in the image of render_scene (x right, y down, px), for labelling
/// the view in 2D.
Eigen::Vector2d project(const Scene3d& scene, int width, int height, const Vec3& point);

}  // namespace apfield
