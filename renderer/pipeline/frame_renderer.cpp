#include "percept/render/frame_renderer.hpp"

#include <sstream>

#include "gl/objects.hpp"
#include "gl/readback.hpp"
#include "methods/registry.hpp"
#include "passes/gbuffer_pass.hpp"
#include "passes/outline_pass.hpp"
#include "passes/scene_gpu.hpp"
#include "percept/core/errors.hpp"

namespace percept::render {
namespace {

// Bytes per pixel of each attachment (gbuffer_pass.cpp's formats) and of the fixed targets.
constexpr double kAttachmentBytes[] = {4, 8, 8, 16, 8, 8, 16, 16};

void check_limits(const Scene& scene, BufferSet buffers, std::size_t methods) {
  GLint max_texture = 0, max_width = 0, max_height = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture);
  glGetIntegerv(GL_MAX_FRAMEBUFFER_WIDTH, &max_width);
  glGetIntegerv(GL_MAX_FRAMEBUFFER_HEIGHT, &max_height);
  const int limit = std::min({max_texture, max_width, max_height});
  if (scene.width > limit || scene.height > limit)
    throw RuntimeError("resolution " + std::to_string(scene.width) + "x" +
                       std::to_string(scene.height) + " exceeds this GL's limit of " +
                       std::to_string(limit) + " pixels per side");
  double per_pixel = 4;  // G-buffer depth test
  std::uint32_t seen = 0;
  for (std::uint32_t b = 0; b < static_cast<std::uint32_t>(Buffer::count); ++b)
    if (buffers.has(static_cast<Buffer>(b))) {
      const auto a = static_cast<std::uint32_t>(attachment_of(static_cast<Buffer>(b)));
      if (!((seen >> a) & 1u)) per_pixel += kAttachmentBytes[a];
      seen |= 1u << a;
    }
  if (buffers.has_motion()) per_pixel += 2 * (8 + 4);
  if (scene.outlines.enabled) per_pixel += 1;
  const double color = scene.output.png_bits == 16 ? 8 : 4;
  per_pixel += static_cast<double>(methods) * (color + 4) + color;  // targets + readback copy
  const double bytes = per_pixel * scene.width * static_cast<double>(scene.height);
  const double budget = 4.0 * (1ull << 30);
  if (bytes > budget) {
    std::ostringstream out;
    out.precision(3);
    out << "resolution " << scene.width << "x" << scene.height << " with these buffers needs "
        << bytes / (1ull << 30) << " GiB of GL memory, over the 4 GiB budget; lower the "
        << "resolution or request fewer buffers";
    throw RuntimeError(out.str());
  }
}

}  // namespace

struct FrameRenderer::Impl {
  const Scene& scene;
  SceneGpu gpu;
  std::vector<std::unique_ptr<Method>> methods;
  BufferSet buffers;
  GBufferPass gbuffer_pass;
  OutlinePass outline_pass;
  const GBufferTargets* gbuffer = nullptr;
  struct Target {
    gl::Texture color, depth;
    gl::Framebuffer framebuffer;
  };
  std::vector<Target> targets;
  double time = 0;
  int frame = 0;

  explicit Impl(const Scene& s) : scene(s), gpu(s) {}
};

FrameRenderer::FrameRenderer(const Scene& scene, BufferSet extra)
    : impl_(std::make_unique<Impl>(scene)) {
  auto& m = *impl_;
  for (const auto& spec : scene.methods) m.methods.push_back(create_method(spec, scene));
  m.buffers = extra;
  for (const auto& method : m.methods) m.buffers.add(method->buffers());
  if (scene.outlines.enabled) m.buffers.add(OutlinePass::needs());
  for (const auto& name : scene.output.exr_buffers) m.buffers.add(*buffer_from_name(name));
  if (scene.still() && m.buffers.has_motion())
    throw RuntimeError("scene '" + scene.name + "' is a still: it has no motion buffers");
  check_limits(scene, m.buffers, m.methods.size());
  const GLenum format = scene.output.png_bits == 16 ? GL_RGBA16 : GL_RGBA8;
  for (auto& method : m.methods) {
    method->prepare(scene);
    Impl::Target target;
    target.color = gl::make_texture(format, scene.width, scene.height);
    target.depth = gl::make_texture(GL_DEPTH_COMPONENT32F, scene.width, scene.height);
    target.framebuffer = gl::make_framebuffer({target.color.id()}, target.depth.id());
    m.targets.push_back(std::move(target));
  }
}

FrameRenderer::~FrameRenderer() = default;

const Scene& FrameRenderer::scene() const { return impl_->scene; }
std::size_t FrameRenderer::method_count() const { return impl_->methods.size(); }
std::string FrameRenderer::method_name(std::size_t method) const {
  return impl_->methods.at(method)->name();
}
BufferSet FrameRenderer::buffers() const { return impl_->buffers; }

void FrameRenderer::render_gbuffer(double t) {
  auto& m = *impl_;
  m.time = t;
  m.frame = static_cast<int>(std::lround(t * m.scene.fps));
  if (!m.buffers.empty()) m.gbuffer = &m.gbuffer_pass.render(m.scene, m.gpu, t, m.buffers);
}

void FrameRenderer::render_method(std::size_t method, double t) {
  auto& m = *impl_;
  static const GBufferTargets kEmpty;
  const auto& target = m.targets.at(method);
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer.id());
  glViewport(0, 0, m.scene.width, m.scene.height);
  MethodFrame frame{
      m.scene,        m.gpu,        m.gbuffer ? *m.gbuffer : kEmpty, m.frame, t, m.scene.width,
      m.scene.height, m.scene.seed, target.framebuffer.id()};
  m.methods[method]->render(frame);
  gl::check_error("rendering method '" + m.methods[method]->name() + "'");
}

void FrameRenderer::render_outlines(std::size_t method) {
  auto& m = *impl_;
  if (!m.scene.outlines.enabled || !m.gbuffer) return;
  m.outline_pass.draw(m.scene.outlines, *m.gbuffer, m.targets.at(method).framebuffer.id());
}

void FrameRenderer::render(double t) {
  render_gbuffer(t);
  for (std::size_t i = 0; i < impl_->methods.size(); ++i) {
    render_method(i, t);
    render_outlines(i);
  }
}

GBufferImages FrameRenderer::read_gbuffer(BufferSet buffers) const {
  if (!impl_->gbuffer) return {};
  return impl_->gbuffer->read(buffers);
}

Image FrameRenderer::read_color(std::size_t method) const {
  const auto& m = *impl_;
  Image image;
  image.width = m.scene.width;
  image.height = m.scene.height;
  image.channels = 4;
  image.bits = m.scene.output.png_bits;
  const GLuint texture = m.targets.at(method).color.id();
  if (image.bits == 16)
    image.data16 = gl::read_texture<std::uint16_t>(texture, image.width, image.height, 4);
  else
    image.data8 = gl::read_texture<std::uint8_t>(texture, image.width, image.height, 4);
  return image;
}

unsigned FrameRenderer::color_texture(std::size_t method) const {
  return impl_->targets.at(method).color.id();
}

void FrameRenderer::finish_gl() { glFinish(); }

}  // namespace percept::render
