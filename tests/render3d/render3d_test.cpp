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
  scene.markers.push_back({{0, 0, 0}, {0, 1, 0}, 16});
  return scene;
}

const std::uint8_t* pixel(const RgbaImage& image, int x, int y) {
  return image.pixels.data() +
         4 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
              static_cast<std::size_t>(x));
}

TEST(RenderScene, DrawsTheSurfacePathAndMarkerOnWhite) {
  const Scene3d scene = bowl();
  const auto image = render_scene(scene, 320, 240);
  ASSERT_TRUE(image.ok()) << image.error().message;
  ASSERT_EQ(image.value().width, 320);
  ASSERT_EQ(image.value().pixels.size(), 320u * 240u * 4u);
  EXPECT_EQ(pixel(image.value(), 0, 0)[0], 255);  // background in the corner
  // The marker sits where project() says the bowl's bottom is.
  const Eigen::Vector2d at = project(scene, 320, 240, {0, 0, 0});
  const std::uint8_t* centre =
      pixel(image.value(), static_cast<int>(at.x()), static_cast<int>(at.y()));
  EXPECT_GT(centre[1], 200);
  EXPECT_LT(centre[0], 60);
  // Somewhere the path's red shows.
  bool red = false;
  for (std::size_t k = 0; k < image.value().pixels.size(); k += 4) {
    const auto* p = image.value().pixels.data() + k;
    red = red || (p[0] > 200 && p[1] < 60 && p[2] < 60);
  }
  EXPECT_TRUE(red);
}

TEST(RenderScene, GivesTheSameImageEveryTimeAndWithEitherBackend) {
  const auto first = render_scene(bowl(), 200, 150, GlBackend::osmesa);
  const auto second = render_scene(bowl(), 200, 150, GlBackend::osmesa);
  ASSERT_TRUE(first.ok()) << first.error().message;
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(first.value().pixels, second.value().pixels);
  const auto egl = render_scene(bowl(), 200, 150, GlBackend::egl);
  if (!egl.ok()) GTEST_SKIP() << "EGL surfaceless unavailable here: " << egl.error().message;
  EXPECT_EQ(first.value().pixels, egl.value().pixels);
}

TEST(RenderScene, PerspectiveAndViewpointChangeTheImage) {
  Scene3d scene = bowl();
  const auto orthographic = render_scene(scene, 160, 120);
  scene.camera.perspective = true;
  const auto perspective = render_scene(scene, 160, 120);
  scene.camera = {.azimuth = 0, .elevation = 90};  // straight down: the bowl is a disc of rings
  const auto top = render_scene(scene, 160, 120);
  ASSERT_TRUE(orthographic.ok() && perspective.ok() && top.ok());
  EXPECT_NE(orthographic.value().pixels, perspective.value().pixels);
  EXPECT_NE(orthographic.value().pixels, top.value().pixels);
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
