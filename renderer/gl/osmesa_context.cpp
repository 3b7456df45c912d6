// OSMesa: Mesa's off-screen software context (llvmpipe), the headless default.
#include "gl/gl.hpp"
// glad first: osmesa.h would otherwise pull in the system GL header.
#include <GL/osmesa.h>

#include <array>

#include "gl/backends.hpp"
#include "percept/core/errors.hpp"

namespace percept::render {
namespace {

void* osmesa_proc(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

class OsmesaContext final : public Context {
 public:
  OsmesaContext() {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           4,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           5,
                           0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!context_) throw RuntimeError("OSMesa could not create an OpenGL 4.5 core context");
    make_current();
    load_gl(osmesa_proc, "OSMesa");
  }
  ~OsmesaContext() override { OSMesaDestroyContext(context_); }

  Backend backend() const override { return Backend::osmesa; }

  void make_current() override {
    // A 1x1 default framebuffer: all rendering goes to framebuffer objects.
    if (!OSMesaMakeCurrent(context_, pixel_.data(), GL_UNSIGNED_BYTE, 1, 1))
      throw RuntimeError("OSMesa could not make its context current");
  }

 private:
  OSMesaContext context_ = nullptr;
  std::array<unsigned char, 4> pixel_{};
};

}  // namespace

std::unique_ptr<Context> create_osmesa_context(const ContextOptions&) {
  return std::make_unique<OsmesaContext>();
}

}  // namespace percept::render
