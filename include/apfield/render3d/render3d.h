#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "apfield/core/error.h"
#include "apfield/core/result.h"
#include "apfield/figure/color.h"
#include "apfield/figure/marks.h"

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

/// The opacity of the parts of lines and marks that the surface hides: they show faded through it,
/// never at full strength as if in front.
inline constexpr double kHiddenOpacity = 0.3;

/// A polyline in data space, drawn with a width in pixels; where the surface hides it, it is drawn
/// at kHiddenOpacity.
struct Polyline3 {
  std::vector<Vec3> points;
  Color color;
  double width = 2.0;  ///< px
};

/// A marked point in data space. render_scene does not draw it: it finds where the point lands
/// in the image and whether the surface hides it, so that the figure draws the mark's own 2D
/// shape and colour (marks.h) over the picture, as every other figure does.
struct Marker3 {
  Vec3 position = Vec3::Zero();
  Mark mark = Mark::start;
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
  /// px left clear on every side of the image: the projected surface with its lines and markers
  /// fills the rest, so that no part of the image stays empty.
  double margin = 24.0;
};

/// The largest 3D image rendered, pixels a side.
inline constexpr int kMaxImage3dSide = 4096;

/// A rendered image, 8-bit straight RGBA, rows from the top.
struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;
};

/// Where a marker of the scene lands in the image, and whether the surface hides it.
struct MarkerView {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  ///< x right, y down, px
  bool hidden = false;  ///< the surface lies in front of the marker's point
};

/// A rendered scene: the image, and where each of the scene's markers lands, in their order.
struct SceneImage {
  RgbaImage image;
  std::vector<MarkerView> markers;
};

/// Which offscreen OpenGL to use.
enum class GlBackend { automatic, osmesa, egl };

/// Draws the scene offscreen with OpenGL 3.3 core (shaders, vertex buffers, 4x multisampling),
/// through OSMesa or EGL's surfaceless platform, whichever is available (automatic tries OSMesa
/// first), and tells which markers the surface hides, from its depth buffer. The view is fitted to
/// the projected scene, inside the scene's margin. width and height: 16 to kMaxImage3dSide px.
/// Fails as a runtime_failure when there is no OpenGL to be had or the GL fails.
Result<SceneImage, Error> render_scene(const Scene3d& scene, int width, int height,
                                       GlBackend backend = GlBackend::automatic);

/// Where a data point lands in the image of render_scene (x right, y down, px), for labelling
/// the view in 2D.
Eigen::Vector2d project(const Scene3d& scene, int width, int height, const Vec3& point);

/// The image height, px, at which the scene fitted to `width` px fills the image within its margin
/// both across and up: the projected scene's own aspect. At least 16 px.
int fitted_height(const Scene3d& scene, int width);

}  // namespace apfield
