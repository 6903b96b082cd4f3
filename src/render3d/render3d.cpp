#include "apfield/render3d/render3d.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "gl_context.h"
#include <Eigen/Geometry>
#include <GL/glcorearb.h>

namespace apfield {
namespace {

using Matrix4 = Eigen::Matrix4f;
using Vector3f = Eigen::Vector3f;

/// The GL 3.3 core functions the renderer calls, looked up through the context.
struct Gl {
#define APFIELD_GL_FUNCTIONS(X)                                              \
  X(PFNGLGETERRORPROC, GetError)                                             \
  X(PFNGLVIEWPORTPROC, Viewport)                                             \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                         \
  X(PFNGLCLEARPROC, Clear)                                                   \
  X(PFNGLENABLEPROC, Enable)                                                 \
  X(PFNGLDISABLEPROC, Disable)                                               \
  X(PFNGLBLENDFUNCPROC, BlendFunc)                                           \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                           \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                           \
  X(PFNGLSTENCILFUNCPROC, StencilFunc)                                       \
  X(PFNGLSTENCILOPPROC, StencilOp)                                           \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                               \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                               \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)               \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                 \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                             \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                             \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                       \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                               \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                         \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                       \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                         \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                       \
  X(PFNGLCREATESHADERPROC, CreateShader)                                     \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                     \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                                   \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                       \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                             \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                   \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                     \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                       \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                     \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                           \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                         \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                     \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                   \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                         \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                             \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                                           \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv)                                         \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                                           \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                           \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                           \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                               \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                               \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                         \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                         \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                         \
  X(PFNGLBUFFERDATAPROC, BufferData)                                         \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                   \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                       \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)               \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)                                     \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                         \
  X(PFNGLFINISHPROC, Finish)
#define APFIELD_GL_MEMBER(type, name) type name = nullptr;
  APFIELD_GL_FUNCTIONS(APFIELD_GL_MEMBER)
#undef APFIELD_GL_MEMBER

  /// Looks every function up; returns the name of one that is missing, if any.
  std::optional<std::string> load(const detail::GlContext& context) {
#define APFIELD_GL_LOAD(type, name)                            \
  name = reinterpret_cast<type>(context.function("gl" #name)); \
  if (name == nullptr) return std::string("gl" #name);
    APFIELD_GL_FUNCTIONS(APFIELD_GL_LOAD)
#undef APFIELD_GL_LOAD
    return std::nullopt;
  }
#undef APFIELD_GL_FUNCTIONS
};

constexpr const char* kSurfaceVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in float value;
uniform mat4 view_projection;
out vec3 surface_normal;
out float surface_value;
void main() {
  gl_Position = view_projection * vec4(position, 1.0);
  surface_normal = normal;
  surface_value = value;
}
)";

// Blinn-Phong under one directional light; colour from the map by height; contour lines where
// height * levels crosses a whole number, one pixel wide whatever the slope (fwidth).
constexpr const char* kSurfaceFragment = R"(#version 330 core
in vec3 surface_normal;
in float surface_value;
uniform vec3 palette[64];
uniform vec3 light_direction;
uniform vec3 eye_direction;
uniform float contour_levels;
out vec4 color;
void main() {
  float t = clamp(surface_value, 0.0, 1.0) * 63.0;
  int i = int(floor(t));
  vec3 base = mix(palette[i], palette[min(i + 1, 63)], t - float(i));
  vec3 n = normalize(surface_normal);
  if (!gl_FrontFacing) n = -n;
  float diffuse = max(dot(n, light_direction), 0.0);
  vec3 halfway = normalize(light_direction + eye_direction);
  float specular = 0.22 * pow(max(dot(n, halfway), 0.0), 48.0);
  vec3 lit = base * (0.38 + 0.62 * diffuse) + vec3(specular);
  if (contour_levels > 0.0) {
    float v = surface_value * contour_levels;
    float distance = abs(fract(v - 0.5) - 0.5) / max(fwidth(v), 1e-6);
    float line = 1.0 - clamp(distance - 0.5, 0.0, 1.0);
    lit = mix(lit, vec3(1.0), 0.5 * line);
  }
  color = vec4(lit, 1.0);
}
)";

// Lines are pulled a little towards the eye, so that a line lying on the surface is not hidden by
// the facets it crosses.
constexpr const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 view_projection;
uniform vec3 toward_eye;
uniform float depth_bias;
void main() { gl_Position = view_projection * vec4(position + toward_eye * depth_bias, 1.0); }
)";

// Core profile lines are one pixel wide: widen each segment into a screen-space quad.
constexpr const char* kLineGeometry = R"(#version 330 core
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 viewport;
uniform float width;
void main() {
  vec4 a = gl_in[0].gl_Position;
  vec4 b = gl_in[1].gl_Position;
  vec2 direction = normalize((b.xy / b.w - a.xy / a.w) * viewport + vec2(1e-9, 0.0));
  vec2 offset = vec2(-direction.y, direction.x) * width / viewport;
  gl_Position = a + vec4(offset * a.w, 0.0, 0.0); EmitVertex();
  gl_Position = a - vec4(offset * a.w, 0.0, 0.0); EmitVertex();
  gl_Position = b + vec4(offset * b.w, 0.0, 0.0); EmitVertex();
  gl_Position = b - vec4(offset * b.w, 0.0, 0.0); EmitVertex();
  EndPrimitive();
}
)";

constexpr const char* kFlatFragment = R"(#version 330 core
uniform vec4 flat_color;
out vec4 color;
void main() { color = flat_color; }
)";

/// How far lines are pulled towards the eye, in the box's units (its largest x-y side is 1).
constexpr float kLineDepthBias = 0.01f;

/// How much farther from the eye than the surface at its pixel a marker's point may lie and
/// still count as in front: the marker is lifted onto the surface, which the mesh only
/// approximates. In the box's units.
constexpr float kMarkerDepthTolerance = 0.02f;

/// The eye's distance from the box's centre, in the box's units.
constexpr float kEyeDistance = 4.0f;

/// The scene's data space mapped into a box centred on the origin, largest x-y side 1.
struct Box {
  double cx, cy, size, z_min, z_span, height;
  Vector3f operator()(const Vec3& p) const {
    return Vector3f(static_cast<float>((p.x() - cx) / size),
                    static_cast<float>((p.y() - cy) / size),
                    static_cast<float>(((p.z() - z_min) / z_span - 0.5) * height));
  }
};

/// The surface's grid point (i, j), in data space.
Vec3 surface_point(const SurfaceMesh& s, int i, int j) {
  const double x = s.x_min + (s.x_max - s.x_min) * i / (s.columns - 1);
  const double y = s.y_min + (s.y_max - s.y_min) * j / (s.rows - 1);
  return {x, y, s.heights[static_cast<std::size_t>(j * s.columns + i)]};
}

Box box_of(const Scene3d& scene) {
  const SurfaceMesh& s = scene.surface;
  const double span = s.z_max > s.z_min ? s.z_max - s.z_min : 1.0;
  return {(s.x_min + s.x_max) / 2,
          (s.y_min + s.y_max) / 2,
          std::max(s.x_max - s.x_min, s.y_max - s.y_min),
          s.z_min,
          span,
          scene.height_scale};
}

/// MATLAB's viewpoint: azimuth counterclockwise from the negative y axis, elevation above x-y.
Vector3f eye_direction(const Camera& camera) {
  const double az = camera.azimuth * std::numbers::pi / 180;
  const double el = camera.elevation * std::numbers::pi / 180;
  return Vector3f(static_cast<float>(std::sin(az) * std::cos(el)),
                  static_cast<float>(-std::cos(az) * std::cos(el)),
                  static_cast<float>(std::sin(el)));
}

Matrix4 look_at(const Vector3f& eye, const Vector3f& up) {
  const Vector3f forward = (-eye).normalized();
  Vector3f right = forward.cross(up);
  if (right.norm() < 1e-6f) right = Vector3f(1, 0, 0);  // looking straight down
  right.normalize();
  const Vector3f true_up = right.cross(forward);
  Matrix4 view = Matrix4::Identity();
  view.block<1, 3>(0, 0) = right.transpose();
  view.block<1, 3>(1, 0) = true_up.transpose();
  view.block<1, 3>(2, 0) = -forward.transpose();
  view(0, 3) = -right.dot(eye);
  view(1, 3) = -true_up.dot(eye);
  view(2, 3) = forward.dot(eye);
  return view;
}

/// The view of the scene from the camera, and how far everything drawn in it reaches: the
/// surface's grid points and the lines' and markers' points.
struct Framing {
  Matrix4 view;
  Eigen::Vector2f low;      ///< the projected scene's least view x, y (over depth in perspective)
  Eigen::Vector2f high;     ///< its greatest
  float nearest, farthest;  ///< the depth of its nearest and farthest points
};

Framing framing(const Scene3d& scene) {
  const Box box = box_of(scene);
  Framing bounds{look_at(eye_direction(scene.camera) * kEyeDistance, Vector3f(0, 0, 1)),
                 Eigen::Vector2f::Constant(1e9f), Eigen::Vector2f::Constant(-1e9f), 1e9f, 0.0f};
  auto include = [&](const Vec3& point) {
    const Vector3f p = box(point);
    const Eigen::Vector4f v = bounds.view * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
    const float depth = -v.z();
    Eigen::Vector2f at(v.x(), v.y());
    if (scene.camera.perspective) at /= depth;
    bounds.low = bounds.low.cwiseMin(at);
    bounds.high = bounds.high.cwiseMax(at);
    bounds.nearest = std::min(bounds.nearest, depth);
    bounds.farthest = std::max(bounds.farthest, depth);
  };
  const SurfaceMesh& s = scene.surface;
  for (int j = 0; j < s.rows; ++j) {
    for (int i = 0; i < s.columns; ++i) include(surface_point(s, i, j));
  }
  for (const Polyline3& line : scene.lines) {
    for (const Vec3& p : line.points) include(p);
  }
  for (const Marker3& marker : scene.markers) include(marker.position);
  return bounds;
}

/// The margin on a side `length` px long: the scene's, but at most a quarter of the side.
float margin_on(const Scene3d& scene, int length) {
  return static_cast<float>(std::clamp(scene.margin, 0.0, length / 4.0));
}

/// The projected scene's width and height in view units, never zero.
Eigen::Vector2f extent_of(const Framing& framing) {
  return (framing.high - framing.low).cwiseMax(1e-6f);
}

/// Whether a point resting on the surface (at most kMarkerDepthTolerance above it) lies on the side
/// of it that the camera cannot see: the drawn triangle under it faces away from the eye, so the
/// sheet it rests on hides it, however close the depth buffer puts the two.
bool on_far_side(const Scene3d& scene, const Vec3& point) {
  const SurfaceMesh& s = scene.surface;
  const double u = (point.x() - s.x_min) / (s.x_max - s.x_min) * (s.columns - 1);
  const double v = (point.y() - s.y_min) / (s.y_max - s.y_min) * (s.rows - 1);
  if (!(u >= 0 && u <= s.columns - 1 && v >= 0 && v <= s.rows - 1)) return false;
  const int i = std::min(static_cast<int>(u), s.columns - 2);
  const int j = std::min(static_cast<int>(v), s.rows - 2);
  // draw_surface's two triangles of the cell, both counterclockwise seen from above: the one
  // below the diagonal and the one above it.
  const bool below_diagonal = u - i >= v - j;
  const Box box = box_of(scene);
  const Vector3f a = box(surface_point(s, i, j));
  const Vector3f b = box(surface_point(s, i + 1, below_diagonal ? j : j + 1));
  const Vector3f c = box(surface_point(s, below_diagonal ? i + 1 : i, j + 1));
  const Vector3f up = (b - a).cross(c - a);
  const Vector3f q = box(point);
  const float ground = a.z() - (up.x() * (q.x() - a.x()) + up.y() * (q.y() - a.y())) / up.z();
  if (q.z() - ground > kMarkerDepthTolerance) return false;
  const Vector3f eye = eye_direction(scene.camera);
  const Vector3f toward_eye = scene.camera.perspective ? Vector3f(eye * kEyeDistance - q) : eye;
  return up.dot(toward_eye) < 0.0f;
}

/// The view and projection that fit the projected scene into a width x height image within the
/// margin, and the depth range they keep.
struct Projection {
  Matrix4 transform;
  float near_plane, far_plane;
  bool perspective;

  /// The distance from the eye along the view axis of a window depth in [0, 1].
  float view_distance(float window_depth) const {
    const float ndc = 2.0f * window_depth - 1.0f;
    const float n = near_plane, f = far_plane;
    return perspective ? 2.0f * f * n / ((f + n) - ndc * (f - n)) : (ndc * (f - n) + f + n) / 2.0f;
  }
};

Projection view_projection(const Scene3d& scene, int width, int height) {
  const Framing fit = framing(scene);
  const Eigen::Vector2f extent = extent_of(fit);
  const Eigen::Vector2f centre = (fit.low + fit.high) / 2.0f;
  const float usable_width = static_cast<float>(width) - 2.0f * margin_on(scene, width);
  const float usable_height = static_cast<float>(height) - 2.0f * margin_on(scene, height);
  const float pixels_per_unit = std::min(usable_width / extent.x(), usable_height / extent.y());
  const float half_width = static_cast<float>(width) / pixels_per_unit / 2.0f;
  const float half_height = static_cast<float>(height) / pixels_per_unit / 2.0f;
  const float near_plane = std::max(0.05f, fit.nearest - 0.5f);
  const float far_plane = fit.farthest + 0.5f;
  Matrix4 projection = Matrix4::Zero();
  projection(0, 0) = 1.0f / half_width;
  projection(1, 1) = 1.0f / half_height;
  if (scene.camera.perspective) {
    projection(0, 2) = centre.x() / half_width;
    projection(1, 2) = centre.y() / half_height;
    projection(2, 2) = -(far_plane + near_plane) / (far_plane - near_plane);
    projection(2, 3) = -2.0f * far_plane * near_plane / (far_plane - near_plane);
    projection(3, 2) = -1.0f;
  } else {
    projection(0, 3) = -centre.x() / half_width;
    projection(1, 3) = -centre.y() / half_height;
    projection(2, 2) = -2.0f / (far_plane - near_plane);
    projection(2, 3) = -(far_plane + near_plane) / (far_plane - near_plane);
    projection(3, 3) = 1.0f;
  }
  return {projection * fit.view, near_plane, far_plane, scene.camera.perspective};
}

/// Owns the GL objects of one render; deletes them however the render ends.
class Renderer {
 public:
  Renderer(Gl& gl, int width, int height) : gl_(gl), width_(width), height_(height) {}
  ~Renderer() {
    for (GLuint program : programs_) gl_.DeleteProgram(program);
    if (!buffers_.empty())
      gl_.DeleteBuffers(static_cast<GLsizei>(buffers_.size()), buffers_.data());
    if (!arrays_.empty())
      gl_.DeleteVertexArrays(static_cast<GLsizei>(arrays_.size()), arrays_.data());
    if (!renderbuffers_.empty()) {
      gl_.DeleteRenderbuffers(static_cast<GLsizei>(renderbuffers_.size()), renderbuffers_.data());
    }
    if (!framebuffers_.empty()) {
      gl_.DeleteFramebuffers(static_cast<GLsizei>(framebuffers_.size()), framebuffers_.data());
    }
  }
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  Result<SceneImage, Error> render(const Scene3d& scene) {
    if (auto error = make_framebuffers()) return Error{ErrorKind::runtime_failure, *error};
    const auto surface = program(kSurfaceVertex, nullptr, kSurfaceFragment);
    const auto lines = program(kLineVertex, kLineGeometry, kFlatFragment);
    if (!surface || !lines) {
      return Error{ErrorKind::runtime_failure, "the GL cannot compile apfield's shaders: " +
                                                   (!surface ? surface.error() : lines.error())};
    }
    const Projection projection = view_projection(scene, width_, height_);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffers_[0]);
    gl_.Viewport(0, 0, width_, height_);
    gl_.ClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    gl_.Enable(GL_DEPTH_TEST);
    gl_.DepthFunc(GL_LEQUAL);
    gl_.Enable(GL_MULTISAMPLE);
    draw_surface(scene, surface.value(), projection.transform);
    draw_lines(scene, lines.value(), projection.transform);
    if (const GLenum error = gl_.GetError(); error != GL_NO_ERROR) {
      return Error{ErrorKind::runtime_failure,
                   "the GL reported error " + std::to_string(error) + " while drawing"};
    }
    const std::vector<float> depth = read_depth();
    auto image = read_back();
    if (!image) return image.error();
    SceneImage result{std::move(image).value(), {}};
    for (const Marker3& marker : scene.markers) {
      result.markers.push_back(marker_view(scene, projection, depth, marker));
    }
    return result;
  }

 private:
  std::optional<std::string> make_framebuffers() {
    framebuffers_.resize(2);
    renderbuffers_.resize(4);
    gl_.GenFramebuffers(2, framebuffers_.data());
    gl_.GenRenderbuffers(4, renderbuffers_.data());
    // 4x multisampled colour, depth and stencil, resolved into plain colour and depth buffers for
    // reading.
    gl_.BindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[0]);
    gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, width_, height_);
    gl_.BindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[1]);
    gl_.RenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH24_STENCIL8, width_, height_);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffers_[0]);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                renderbuffers_[0]);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                renderbuffers_[1]);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                                renderbuffers_[1]);
    if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      return "the GL has no multisampled framebuffer of this size";
    }
    gl_.BindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[2]);
    gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, framebuffers_[1]);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                renderbuffers_[2]);
    gl_.BindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[3]);
    gl_.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width_, height_);
    gl_.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                renderbuffers_[3]);
    if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      return "the GL has no framebuffer of this size";
    }
    return std::nullopt;
  }

  Result<GLuint, std::string> program(const char* vertex, const char* geometry,
                                      const char* fragment) {
    const GLuint id = gl_.CreateProgram();
    programs_.push_back(id);
    for (const auto& [type, source] :
         {std::pair{GL_VERTEX_SHADER, vertex}, std::pair{GL_GEOMETRY_SHADER, geometry},
          std::pair{GL_FRAGMENT_SHADER, fragment}}) {
      if (source == nullptr) continue;
      const GLuint shader = gl_.CreateShader(static_cast<GLenum>(type));
      gl_.ShaderSource(shader, 1, &source, nullptr);
      gl_.CompileShader(shader);
      GLint compiled = 0;
      gl_.GetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
      if (!compiled) {
        std::array<char, 1024> log{};
        gl_.GetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
        gl_.DeleteShader(shader);
        return std::string(log.data());
      }
      gl_.AttachShader(id, shader);
      gl_.DeleteShader(shader);
    }
    gl_.LinkProgram(id);
    GLint linked = 0;
    gl_.GetProgramiv(id, GL_LINK_STATUS, &linked);
    if (!linked) {
      std::array<char, 1024> log{};
      gl_.GetProgramInfoLog(id, static_cast<GLsizei>(log.size()), nullptr, log.data());
      return std::string(log.data());
    }
    return id;
  }

  /// A vertex array with one buffer of floats, `components` per attribute as given.
  void upload(const std::vector<float>& data, std::initializer_list<int> components) {
    GLuint array = 0, buffer = 0;
    gl_.GenVertexArrays(1, &array);
    gl_.GenBuffers(1, &buffer);
    arrays_.push_back(array);
    buffers_.push_back(buffer);
    gl_.BindVertexArray(array);
    gl_.BindBuffer(GL_ARRAY_BUFFER, buffer);
    gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)),
                   data.data(), GL_STATIC_DRAW);
    int stride = 0;
    for (int c : components) stride += c;
    std::size_t offset = 0;
    GLuint location = 0;
    for (int c : components) {
      gl_.VertexAttribPointer(location, c, GL_FLOAT, GL_FALSE,
                              stride * static_cast<int>(sizeof(float)),
                              reinterpret_cast<const void*>(offset * sizeof(float)));
      gl_.EnableVertexAttribArray(location++);
      offset += static_cast<std::size_t>(c);
    }
  }

  void set_transform(GLuint program, const Matrix4& transform) {
    gl_.UseProgram(program);
    gl_.UniformMatrix4fv(gl_.GetUniformLocation(program, "view_projection"), 1, GL_FALSE,
                         transform.data());
  }

  void draw_surface(const Scene3d& scene, GLuint program, const Matrix4& transform) {
    const SurfaceMesh& s = scene.surface;
    const Box box = box_of(scene);
    auto point = [&](int i, int j) { return surface_point(s, i, j); };
    std::vector<float> vertices;
    vertices.reserve(static_cast<std::size_t>(s.columns * s.rows) * 7);
    for (int j = 0; j < s.rows; ++j) {
      for (int i = 0; i < s.columns; ++i) {
        const Vector3f p = box(point(i, j));
        // Central differences for the normal, one-sided at the edges.
        const Vector3f dx =
            box(point(std::min(i + 1, s.columns - 1), j)) - box(point(std::max(i - 1, 0), j));
        const Vector3f dy =
            box(point(i, std::min(j + 1, s.rows - 1))) - box(point(i, std::max(j - 1, 0)));
        const Vector3f normal = dx.cross(dy).normalized();
        const double value = (point(i, j).z() - s.z_min) / box.z_span;
        vertices.insert(vertices.end(), {p.x(), p.y(), p.z(), normal.x(), normal.y(), normal.z(),
                                         static_cast<float>(value)});
      }
    }
    upload(vertices, {3, 3, 1});
    std::vector<GLuint> indices;
    for (int j = 0; j + 1 < s.rows; ++j) {
      for (int i = 0; i + 1 < s.columns; ++i) {
        const auto k = static_cast<GLuint>(j * s.columns + i);
        const auto up = static_cast<GLuint>(k + static_cast<GLuint>(s.columns));
        indices.insert(indices.end(), {k, k + 1, up + 1, k, up + 1, up});
      }
    }
    GLuint index_buffer = 0;
    gl_.GenBuffers(1, &index_buffer);
    buffers_.push_back(index_buffer);
    gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer);
    gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                   static_cast<GLsizeiptr>(indices.size() * sizeof(GLuint)), indices.data(),
                   GL_STATIC_DRAW);

    set_transform(program, transform);
    std::array<float, 64 * 3> palette{};
    for (std::size_t k = 0; k < 64; ++k) {
      const Color c = color_at(s.map, static_cast<double>(k) / 63.0);
      palette[3 * k] = static_cast<float>(c.red);
      palette[3 * k + 1] = static_cast<float>(c.green);
      palette[3 * k + 2] = static_cast<float>(c.blue);
    }
    gl_.Uniform3fv(gl_.GetUniformLocation(program, "palette"), 64, palette.data());
    const Vector3f eye = eye_direction(scene.camera);
    // The light comes from over the viewer's left shoulder, as in MATLAB's camlight headlight.
    const Vector3f light = (eye + Vector3f(-0.4f, 0.3f, 0.8f)).normalized();
    gl_.Uniform3f(gl_.GetUniformLocation(program, "light_direction"), light.x(), light.y(),
                  light.z());
    gl_.Uniform3f(gl_.GetUniformLocation(program, "eye_direction"), eye.x(), eye.y(), eye.z());
    gl_.Uniform1f(gl_.GetUniformLocation(program, "contour_levels"),
                  static_cast<float>(s.contour_levels > 0 ? s.contour_levels + 1 : 0));
    gl_.DrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT, nullptr);
  }

  /// Each line twice: at full strength where it lies in front of the surface, then faded where
  /// the surface hides it. Lines leave the depth buffer to the surface alone, so that markers are
  /// tested against the surface only.
  void draw_lines(const Scene3d& scene, GLuint program, const Matrix4& transform) {
    const Box box = box_of(scene);
    set_transform(program, transform);
    gl_.Uniform2f(gl_.GetUniformLocation(program, "viewport"), static_cast<float>(width_),
                  static_cast<float>(height_));
    const Vector3f eye = eye_direction(scene.camera);
    gl_.Uniform3f(gl_.GetUniformLocation(program, "toward_eye"), eye.x(), eye.y(), eye.z());
    gl_.Uniform1f(gl_.GetUniformLocation(program, "depth_bias"), kLineDepthBias);
    gl_.DepthMask(GL_FALSE);
    gl_.Enable(GL_BLEND);
    gl_.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    gl_.Enable(GL_STENCIL_TEST);
    for (const Polyline3& line : scene.lines) {
      if (line.points.size() < 2) continue;
      std::vector<float> segments;
      for (std::size_t k = 1; k < line.points.size(); ++k) {
        for (const Vec3* p : {&line.points[k - 1], &line.points[k]}) {
          const Vector3f q = box(*p);
          segments.insert(segments.end(), {q.x(), q.y(), q.z()});
        }
      }
      upload(segments, {3});
      gl_.Uniform1f(gl_.GetUniformLocation(program, "width"), static_cast<float>(line.width / 2));
      const auto count = static_cast<GLsizei>(segments.size() / 3);
      gl_.DepthFunc(GL_LEQUAL);
      gl_.StencilFunc(GL_ALWAYS, 0, 0xff);
      gl_.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
      set_color(program, line.color, 1.0);
      gl_.DrawArrays(GL_LINES, 0, count);
      // Each hidden sample is drawn once, so that overlapping segments do not add up their alpha.
      gl_.Clear(GL_STENCIL_BUFFER_BIT);
      gl_.DepthFunc(GL_GREATER);
      gl_.StencilFunc(GL_EQUAL, 0, 0xff);
      gl_.StencilOp(GL_KEEP, GL_KEEP, GL_INCR);
      set_color(program, line.color, kHiddenOpacity);
      gl_.DrawArrays(GL_LINES, 0, count);
    }
    gl_.Disable(GL_STENCIL_TEST);
    gl_.Disable(GL_BLEND);
    gl_.DepthFunc(GL_LEQUAL);
    gl_.DepthMask(GL_TRUE);
  }

  void set_color(GLuint program, const Color& color, double opacity) {
    gl_.Uniform4f(gl_.GetUniformLocation(program, "flat_color"), static_cast<float>(color.red),
                  static_cast<float>(color.green), static_cast<float>(color.blue),
                  static_cast<float>(color.alpha * opacity));
  }

  /// The surface's depth at every pixel, window depth in [0, 1], rows from the bottom. read_back,
  /// called next, reports the GL's errors.
  std::vector<float> read_depth() {
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffers_[0]);
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffers_[1]);
    gl_.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_DEPTH_BUFFER_BIT,
                        GL_NEAREST);
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffers_[1]);
    std::vector<float> depth(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_));
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl_.ReadPixels(0, 0, width_, height_, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    return depth;
  }

  /// Where the marker lands, and whether the surface hides it: it lies on the surface's far side,
  /// or the surface at its pixel lies in front of it.
  MarkerView marker_view(const Scene3d& scene, const Projection& projection,
                         const std::vector<float>& depth, const Marker3& marker) const {
    const Vector3f q = box_of(scene)(marker.position);
    const Eigen::Vector4f clip = projection.transform * Eigen::Vector4f(q.x(), q.y(), q.z(), 1.0f);
    const Eigen::Vector3d ndc = (clip.head<3>() / clip.w()).cast<double>();
    MarkerView view{{(ndc.x() + 1.0) / 2.0 * width_, (1.0 - ndc.y()) / 2.0 * height_},
                    on_far_side(scene, marker.position)};
    const auto column = static_cast<int>(std::floor(view.pixel.x()));
    const auto row = static_cast<int>(std::floor((ndc.y() + 1.0) / 2.0 * height_));  // GL's, up
    if (column < 0 || column >= width_ || row < 0 || row >= height_) return view;
    const float surface = depth[static_cast<std::size_t>(row) * static_cast<std::size_t>(width_) +
                                static_cast<std::size_t>(column)];
    view.hidden =
        view.hidden || projection.view_distance(static_cast<float>((ndc.z() + 1.0) / 2.0)) >
                           projection.view_distance(surface) + kMarkerDepthTolerance;
    return view;
  }

  Result<RgbaImage, Error> read_back() {
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffers_[0]);
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffers_[1]);
    gl_.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT,
                        GL_NEAREST);
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffers_[1]);
    const auto columns = static_cast<std::size_t>(width_);
    const auto rows = static_cast<std::size_t>(height_);
    RgbaImage image{width_, height_, std::vector<std::uint8_t>(columns * rows * 4)};
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
    gl_.Finish();
    if (const GLenum error = gl_.GetError(); error != GL_NO_ERROR) {
      return Error{ErrorKind::runtime_failure,
                   "the GL reported error " + std::to_string(error) + " reading the image"};
    }
    // GL rows run bottom-up.
    const std::size_t row = columns * 4;
    for (std::size_t y = 0; y < rows / 2; ++y) {
      auto top = image.pixels.begin() + static_cast<std::ptrdiff_t>(y * row);
      std::swap_ranges(top, top + static_cast<std::ptrdiff_t>(row),
                       image.pixels.begin() + static_cast<std::ptrdiff_t>((rows - 1 - y) * row));
    }
    return image;
  }

  Gl& gl_;
  int width_;
  int height_;
  std::vector<GLuint> programs_, buffers_, arrays_, renderbuffers_, framebuffers_;
};

}  // namespace

Result<SceneImage, Error> render_scene(const Scene3d& scene, int width, int height,
                                       GlBackend backend) {
  if (width < 16 || height < 16 || width > kMaxImage3dSide || height > kMaxImage3dSide) {
    return Error{ErrorKind::runtime_failure, "a " + std::to_string(width) + " x " +
                                                 std::to_string(height) +
                                                 " px 3D view is outside the limit of 16 to " +
                                                 std::to_string(kMaxImage3dSide) + " px a side"};
  }
  const SurfaceMesh& s = scene.surface;
  if (s.columns < 2 || s.rows < 2 ||
      s.heights.size() != static_cast<std::size_t>(s.columns) * static_cast<std::size_t>(s.rows)) {
    return Error{ErrorKind::runtime_failure,
                 "the surface mesh needs at least 2 x 2 heights, one per grid point"};
  }
  auto context = detail::create_gl_context(backend);
  if (!context) return Error{ErrorKind::runtime_failure, context.error()};
  Gl gl;
  if (const auto missing = gl.load(*context.value())) {
    return Error{ErrorKind::runtime_failure, context.value()->name() + " lacks " + *missing};
  }
  Renderer renderer(gl, width, height);
  return renderer.render(scene);
}

Eigen::Vector2d project(const Scene3d& scene, int width, int height, const Vec3& point) {
  const Vector3f q = box_of(scene)(point);
  const Eigen::Vector4f clip =
      view_projection(scene, width, height).transform * Eigen::Vector4f(q.x(), q.y(), q.z(), 1.0f);
  const auto x = static_cast<double>(clip.x() / clip.w());
  const auto y = static_cast<double>(clip.y() / clip.w());
  return {(x + 1) / 2 * width, (1 - y) / 2 * height};
}

int fitted_height(const Scene3d& scene, int width) {
  const Eigen::Vector2f extent = extent_of(framing(scene));
  const float margin = margin_on(scene, width);
  const float usable_width = static_cast<float>(width) - 2.0f * margin;
  const float height = usable_width * extent.y() / extent.x() + 2.0f * margin;
  return std::clamp(static_cast<int>(std::lround(height)), 16, kMaxImage3dSide);
}

}  // namespace apfield
