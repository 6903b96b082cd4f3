#include "apfield/render3d/render3d.h"

#include <cmath>

#include <gtest/gtest.h>

namespace apfield {
namespace {

/// A bowl z = x^2 + y^2 over [-1, 1]^2 with a path across it and a marker at its bottom.
Scene3d bowl() {
  Scene3d scene;
  SurfaceMesh& s = scene.surface;
  s.x_min = -1;
  s.x_max = 1;
  s.y_min = -1;
  s.y_max = 1;
  s.columns = 41;
  s.rows = 41;
  for (int j = 0; j < s.rows; ++j) {
    for (int i = 0; i < s.columns; ++i) {
      const double x = -1 + 2.0 * i / 40;
      const double y = -1 + 2.0 * j / 40;
      s.heights.push_back(x * x + y * y);
    }
  }
  s.z_min = 0;
  s.z_max = 2;
  s.contour_levels = 6;
  Polyline3 path{.color = {1, 0, 0}, .width = 4};
  for (int k = 0; k <= 20; ++k) {
    const double x = -0.9 + 1.8 * k / 20;
    path.points.push_back({x, 0, x * x + 0.02});
  }
  scene.lines.push_back(path);
  scene.markers.push_back({{0, 0, 0}, Mark::goal});
  return scene;
}

/// A flat floor z = 0 over [-1, 1]^2 with a wall 0.2 thick and 1 high along the x axis, seen from
/// the front (-y) and low, so that the wall hides a strip of floor behind it.
Scene3d wall() {
  Scene3d scene;
  SurfaceMesh& s = scene.surface;
  s.x_min = -1;
  s.x_max = 1;
  s.y_min = -1;
  s.y_max = 1;
  s.columns = 81;
  s.rows = 81;
  for (int j = 0; j < s.rows; ++j) {
    const double y = -1 + 2.0 * j / 80;
    for (int i = 0; i < s.columns; ++i) s.heights.push_back(std::abs(y) <= 0.1 ? 1.0 : 0.0);
  }
  s.z_min = 0;
  s.z_max = 1;
  s.map = ColorMap::coolwarm;
  scene.camera = {.azimuth = 0, .elevation = 20};
  return scene;
}

/// A red line along x on the wall scene's floor at `y`.
Polyline3 floor_line(double y) {
  return {.points = {{-0.8, y, 0.01}, {0.8, y, 0.01}}, .color = {1, 0, 0}, .width = 8};
}

const std::uint8_t* pixel(const RgbaImage& image, int x, int y) {
  return image.pixels.data() +
         4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
              static_cast<std::size_t>(x));
}

/// How much of the line's colour the pixel at `at` has over the surface alone: 0 none, 1 the
/// line's colour, measured along the colour difference between the two images' pixels and red.
double line_strength(const RgbaImage& with, const RgbaImage& without, const Eigen::Vector2d& at) {
  const std::uint8_t* p = pixel(with, static_cast<int>(at.x()), static_cast<int>(at.y()));
  const std::uint8_t* s = pixel(without, static_cast<int>(at.x()), static_cast<int>(at.y()));
  const Eigen::Vector3d line(255, 0, 0);
  const Eigen::Vector3d surface(s[0], s[1], s[2]);
  const Eigen::Vector3d drawn(p[0], p[1], p[2]);
  return (drawn - surface).dot(line - surface) / (line - surface).squaredNorm();
}

TEST(RenderScene, DrawsTheSurfaceAndPathOnWhiteAndPlacesTheMarker) {
  const Scene3d scene = bowl();
  const auto rendered = render_scene(scene, 320, 240);
  ASSERT_TRUE(rendered.ok()) << rendered.error().message;
  const RgbaImage& image = rendered.value().image;
  ASSERT_EQ(image.width, 320);
  ASSERT_EQ(image.pixels.size(), 320u * 240u * 4u);
  EXPECT_EQ(pixel(image, 0, 0)[0], 255);  // background in the corner
  // The marker is not drawn; it lands where project() says the bowl's bottom is, in view.
  ASSERT_EQ(rendered.value().markers.size(), 1u);
  const MarkerView& marker = rendered.value().markers[0];
  EXPECT_LT((marker.pixel - project(scene, 320, 240, {0, 0, 0})).norm(), 1e-3);
  EXPECT_FALSE(marker.hidden);
  // Somewhere the path's red shows.
  bool red = false;
  for (std::size_t k = 0; k < image.pixels.size(); k += 4) {
    const auto* p = image.pixels.data() + k;
    red = red || (p[0] > 200 && p[1] < 60 && p[2] < 60);
  }
  EXPECT_TRUE(red);
}

TEST(RenderScene, TellsWhichMarkersTheSurfaceHides) {
  Scene3d scene = wall();
  scene.markers = {{{0, 0.5, 0}, Mark::goal},              // behind the wall
                   {{0, -0.5, 0}, Mark::start},            // in front of it
                   {{0.5, 0, 1}, Mark::end},               // on top of it
                   {{0, 0.5, 0.9}, Mark::local_minimum}};  // above the floor behind, in view
  const auto rendered = render_scene(scene, 320, 240);
  ASSERT_TRUE(rendered.ok()) << rendered.error().message;
  const auto& markers = rendered.value().markers;
  ASSERT_EQ(markers.size(), 4u);
  EXPECT_TRUE(markers[0].hidden);
  EXPECT_FALSE(markers[1].hidden);
  EXPECT_FALSE(markers[2].hidden);
  EXPECT_FALSE(markers[3].hidden);
}

// Seen from below, a marker on the bowl's floor is hidden by the floor itself, though the depth
// buffer puts the sheet only a hair in front of it.
TEST(RenderScene, HidesAMarkerOnTheSurfacesFarSide) {
  Scene3d scene = bowl();
  scene.camera.elevation = -30;
  scene.markers = {{{0, 0, 0.001}, Mark::goal}};
  const auto below = render_scene(scene, 160, 120);
  scene.camera.elevation = 30;
  const auto above = render_scene(scene, 160, 120);
  ASSERT_TRUE(below.ok() && above.ok());
  EXPECT_TRUE(below.value().markers[0].hidden);
  EXPECT_FALSE(above.value().markers[0].hidden);
}

// A line the wall hides is drawn at kHiddenOpacity, 30 %: its pixel holds at most 35 % of the
// line's colour over the wall's (antialiasing and rounding take the rest). One in front is whole.
TEST(RenderScene, FadesTheLineTheSurfaceHides) {
  Scene3d scene = wall();
  const auto without = render_scene(scene, 320, 240);
  scene.lines = {floor_line(0.5), floor_line(-0.5)};
  const auto with = render_scene(scene, 320, 240);
  ASSERT_TRUE(with.ok() && without.ok());
  for (const double x : {-0.4, 0.0, 0.3}) {
    const Eigen::Vector2d behind = project(scene, 320, 240, {x, 0.5, 0.01});
    const double hidden = line_strength(with.value().image, without.value().image, behind);
    EXPECT_LE(hidden, 0.35) << "at x = " << x;
    EXPECT_GE(hidden, 0.2) << "at x = " << x;  // faded, not gone
    const Eigen::Vector2d in_front = project(scene, 320, 240, {x, -0.5, 0.01});
    EXPECT_GE(line_strength(with.value().image, without.value().image, in_front), 0.9);
  }
}

/// The smallest box holding every pixel that is not the white background: its width and height
/// as fractions of the image's.
Eigen::Vector2d drawn_fraction(const RgbaImage& image) {
  int left = image.width, right = -1, top = image.height, bottom = -1;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = pixel(image, x, y);
      if (p[0] == 255 && p[1] == 255 && p[2] == 255) continue;
      left = std::min(left, x);
      right = std::max(right, x);
      top = std::min(top, y);
      bottom = std::max(bottom, y);
    }
  }
  return {static_cast<double>(right - left + 1) / image.width,
          static_cast<double>(bottom - top + 1) / image.height};
}

// Fitted to the projected surface, the view leaves no side of the image empty: what is drawn
// spans at least 90 % of the width and of the height, from any viewpoint, in either projection.
TEST(RenderScene, FitsTheViewToTheProjectedScene) {
  for (const Camera camera : {Camera{}, Camera{.azimuth = 125, .elevation = 38},
                              Camera{.azimuth = -20, .elevation = 60, .perspective = true}}) {
    Scene3d scene = bowl();
    scene.camera = camera;
    scene.margin = 8;
    const int height = fitted_height(scene, 320);
    const auto rendered = render_scene(scene, 320, height);
    ASSERT_TRUE(rendered.ok()) << rendered.error().message;
    const Eigen::Vector2d drawn = drawn_fraction(rendered.value().image);
    EXPECT_GE(drawn.x(), 0.9) << "azimuth " << camera.azimuth;
    EXPECT_GE(drawn.y(), 0.9) << "azimuth " << camera.azimuth;
  }
}

TEST(FittedHeight, IsTheProjectedScenesAspect) {
  Scene3d scene = bowl();
  scene.camera = {.azimuth = 0, .elevation = 90};  // a square from straight above
  scene.margin = 10;
  EXPECT_NEAR(fitted_height(scene, 300), 300, 2);
  scene.camera = {.azimuth = 0, .elevation = 20};  // seen low, it is wide and flat
  EXPECT_LT(fitted_height(scene, 300), 200);
}

TEST(RenderScene, GivesTheSameImageEveryTimeAndWithEitherBackend) {
  const auto first = render_scene(bowl(), 200, 150, GlBackend::osmesa);
  const auto second = render_scene(bowl(), 200, 150, GlBackend::osmesa);
  ASSERT_TRUE(first.ok()) << first.error().message;
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(first.value().image.pixels, second.value().image.pixels);
  const auto egl = render_scene(bowl(), 200, 150, GlBackend::egl);
  if (!egl.ok()) GTEST_SKIP() << "EGL surfaceless unavailable here: " << egl.error().message;
  EXPECT_EQ(first.value().image.pixels, egl.value().image.pixels);
}

TEST(RenderScene, PerspectiveAndViewpointChangeTheImage) {
  Scene3d scene = bowl();
  const auto orthographic = render_scene(scene, 160, 120);
  scene.camera.perspective = true;
  const auto perspective = render_scene(scene, 160, 120);
  scene.camera = {.azimuth = 0, .elevation = 90};  // straight down: the bowl is a disc of rings
  const auto top = render_scene(scene, 160, 120);
  ASSERT_TRUE(orthographic.ok() && perspective.ok() && top.ok());
  EXPECT_NE(orthographic.value().image.pixels, perspective.value().image.pixels);
  EXPECT_NE(orthographic.value().image.pixels, top.value().image.pixels);
}

TEST(RenderScene, RefusesBadSizesAndMeshes) {
  EXPECT_FALSE(render_scene(bowl(), 8, 100).ok());
  EXPECT_FALSE(render_scene(bowl(), kMaxImage3dSide + 1, 100).ok());
  Scene3d broken = bowl();
  broken.surface.heights.pop_back();
  const auto result = render_scene(broken, 100, 100);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().message.find("one per grid point"), std::string::npos);
}

TEST(Project, PutsTheViewCentreInTheImageCentreFromStraightAbove) {
  Scene3d scene = bowl();
  scene.camera = {.azimuth = 0, .elevation = 90};
  const Eigen::Vector2d centre = project(scene, 200, 200, {0, 0, 1});
  EXPECT_NEAR(centre.x(), 100, 1.0);
  EXPECT_NEAR(centre.y(), 100, 1.0);
  // Azimuth 0 looks along +y: +x is to the right, +y up the image.
  EXPECT_GT(project(scene, 200, 200, {1, 0, 1}).x(), 150);
  EXPECT_LT(project(scene, 200, 200, {0, 1, 1}).y(), 50);
}

}  // namespace
}  // namespace apfield
