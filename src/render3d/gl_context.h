#pragma once

#include <memory>
#include <string>

#include "apfield/render3d/render3d.h"

namespace apfield::detail {

/// A current OpenGL 3.3 core context with no window, and its way to look up GL functions.
/// OSMesa today; EGL surfaceless for Mesa 25.1 and later, which removed OSMesa.
class GlContext {
 public:
  virtual ~GlContext() = default;
  /// The address of a GL function, or nullptr.
  virtual void* function(const char* name) const = 0;
  /// "OSMesa" or "EGL surfaceless".
  virtual std::string name() const = 0;
};

/// Opens the libraries at run time (neither is a link-time dependency) and makes a context
/// current on this thread. Fails with a sentence naming what is missing.
Result<std::unique_ptr<GlContext>, std::string> create_gl_context(GlBackend backend);

}  // namespace apfield::detail
