#include "gl_context.h"

#include <array>
#include <vector>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

namespace apfield::detail {
namespace {

/// A library opened with dlopen, closed when done.
class Library {
 public:
  explicit Library(const char* file) : handle_(::dlopen(file, RTLD_NOW | RTLD_LOCAL)) {}
  ~Library() {
    if (handle_ != nullptr) ::dlclose(handle_);
  }
  Library(const Library&) = delete;
  Library& operator=(const Library&) = delete;
  bool loaded() const { return handle_ != nullptr; }
  template <class Function>
  Function symbol(const char* name) const {
    return reinterpret_cast<Function>(::dlsym(handle_, name));
  }

 private:
  void* handle_;
};

class OsMesaContext final : public GlContext {
 public:
  static Result<std::unique_ptr<GlContext>, std::string> create() {
    auto context = std::unique_ptr<OsMesaContext>(new OsMesaContext);
    if (!context->library_.loaded()) return std::string("libOSMesa.so.8 is not installed");
    const auto create = context->library_.symbol<OSMesaContext (*)(const int*, OSMesaContext)>(
        "OSMesaCreateContextAttribs");
    const auto make_current =
        context->library_.symbol<GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei)>(
            "OSMesaMakeCurrent");
    context->destroy_ = context->library_.symbol<void (*)(OSMesaContext)>("OSMesaDestroyContext");
    context->lookup_ = context->library_.symbol<void* (*)(const char*)>("OSMesaGetProcAddress");
    if (create == nullptr || make_current == nullptr || context->destroy_ == nullptr ||
        context->lookup_ == nullptr) {
      return std::string("libOSMesa lacks the functions apfield needs");
    }
    const std::array<int, 11> attributes{OSMESA_FORMAT,
                                         OSMESA_RGBA,
                                         OSMESA_DEPTH_BITS,
                                         24,
                                         OSMESA_PROFILE,
                                         OSMESA_CORE_PROFILE,
                                         OSMESA_CONTEXT_MAJOR_VERSION,
                                         3,
                                         OSMESA_CONTEXT_MINOR_VERSION,
                                         3,
                                         0};
    context->context_ = create(attributes.data(), nullptr);
    if (context->context_ == nullptr) return std::string("OSMesa has no OpenGL 3.3 core context");
    // Drawing goes to framebuffer objects; the default buffer only has to exist.
    if (!make_current(context->context_, context->buffer_.data(), GL_UNSIGNED_BYTE, 4, 4)) {
      return std::string("OSMesa cannot make its context current");
    }
    return std::unique_ptr<GlContext>(std::move(context));
  }

  ~OsMesaContext() override {
    if (context_ != nullptr) destroy_(context_);
  }
  void* function(const char* name) const override { return lookup_(name); }
  std::string name() const override { return "OSMesa"; }

 private:
  OsMesaContext() : library_("libOSMesa.so.8") {}
  Library library_;
  OSMesaContext context_ = nullptr;
  void (*destroy_)(OSMesaContext) = nullptr;
  void* (*lookup_)(const char*) = nullptr;
  std::array<unsigned char, 4 * 4 * 4> buffer_{};
};

class EglContext final : public GlContext {
 public:
  static Result<std::unique_ptr<GlContext>, std::string> create() {
    auto context = std::unique_ptr<EglContext>(new EglContext);
    if (!context->library_.loaded()) return std::string("libEGL.so.1 is not installed");
    const auto& lib = context->library_;
    context->lookup_ = lib.symbol<void* (*)(const char*)>("eglGetProcAddress");
    const auto initialize =
        lib.symbol<EGLBoolean (*)(EGLDisplay, EGLint*, EGLint*)>("eglInitialize");
    const auto bind_api = lib.symbol<EGLBoolean (*)(EGLenum)>("eglBindAPI");
    const auto choose =
        lib.symbol<EGLBoolean (*)(EGLDisplay, const EGLint*, EGLConfig*, EGLint, EGLint*)>(
            "eglChooseConfig");
    const auto create_context =
        lib.symbol<EGLContext (*)(EGLDisplay, EGLConfig, EGLContext, const EGLint*)>(
            "eglCreateContext");
    const auto make_current =
        lib.symbol<EGLBoolean (*)(EGLDisplay, EGLSurface, EGLSurface, EGLContext)>(
            "eglMakeCurrent");
    context->destroy_ = lib.symbol<EGLBoolean (*)(EGLDisplay, EGLContext)>("eglDestroyContext");
    context->terminate_ = lib.symbol<EGLBoolean (*)(EGLDisplay)>("eglTerminate");
    if (context->lookup_ == nullptr || initialize == nullptr || bind_api == nullptr ||
        choose == nullptr || create_context == nullptr || make_current == nullptr ||
        context->destroy_ == nullptr || context->terminate_ == nullptr) {
      return std::string("libEGL lacks the functions apfield needs");
    }
    const auto platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        context->lookup_("eglGetPlatformDisplayEXT"));
    if (platform_display == nullptr) return std::string("EGL has no platform displays");
    context->display_ =
        platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (context->display_ == EGL_NO_DISPLAY || !initialize(context->display_, &major, &minor)) {
      context->display_ = EGL_NO_DISPLAY;
      return std::string("EGL has no surfaceless platform (EGL_MESA_platform_surfaceless)");
    }
    bind_api(EGL_OPENGL_API);
    const std::array<EGLint, 5> config_attributes{EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                                  EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    choose(context->display_, config_attributes.data(), &config, 1, &configs);
    const std::array<EGLint, 7> context_attributes{EGL_CONTEXT_MAJOR_VERSION,
                                                   3,
                                                   EGL_CONTEXT_MINOR_VERSION,
                                                   3,
                                                   EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                                   EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                                   EGL_NONE};
    context->context_ = create_context(context->display_, configs > 0 ? config : nullptr,
                                       EGL_NO_CONTEXT, context_attributes.data());
    if (context->context_ == EGL_NO_CONTEXT) {
      return std::string("EGL has no OpenGL 3.3 core context");
    }
    if (!make_current(context->display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context->context_)) {
      return std::string("EGL cannot make a surfaceless context current");
    }
    return std::unique_ptr<GlContext>(std::move(context));
  }

  ~EglContext() override {
    if (context_ != EGL_NO_CONTEXT) destroy_(display_, context_);
    if (display_ != EGL_NO_DISPLAY) terminate_(display_);
  }
  void* function(const char* name) const override { return lookup_(name); }
  std::string name() const override { return "EGL surfaceless"; }

 private:
  EglContext() : library_("libEGL.so.1") {}
  Library library_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  void* (*lookup_)(const char*) = nullptr;
  EGLBoolean (*destroy_)(EGLDisplay, EGLContext) = nullptr;
  EGLBoolean (*terminate_)(EGLDisplay) = nullptr;
};

}  // namespace

Result<std::unique_ptr<GlContext>, std::string> create_gl_context(GlBackend backend) {
  if (backend == GlBackend::osmesa) return OsMesaContext::create();
  if (backend == GlBackend::egl) return EglContext::create();
  auto osmesa = OsMesaContext::create();
  if (osmesa) return osmesa;
  auto egl = EglContext::create();
  if (egl) return egl;
  return "no offscreen OpenGL: " + osmesa.error() + "; " + egl.error() +
         " (Debian: apt-get install libosmesa6 or libegl1 libegl-mesa0)";
}

}  // namespace apfield::detail
