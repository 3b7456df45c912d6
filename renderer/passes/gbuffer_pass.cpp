#include "passes/gbuffer_pass.hpp"

#include <limits>

#include "gl/readback.hpp"
#include "percept/core/errors.hpp"
#include "shaders/shaders.hpp"

namespace percept::render {
namespace {

constexpr std::size_t kAttachments = static_cast<std::size_t>(Attachment::count);

struct AttachmentInfo {
  const char* define;
  GLenum format;
};
constexpr AttachmentInfo kInfo[kAttachments] = {
    {"DEPTH", GL_R32F},          {"NORMAL", GL_RGBA16F},     {"IDS", GL_RG32UI},
    {"POSITION", GL_RGBA32F},    {"UV", GL_RG32F},           {"SHADING", GL_RGBA16F},
    {"MOTION_PREV", GL_RGBA32F}, {"MOTION_NEXT", GL_RGBA32F}};

std::uint32_t attachments_for(BufferSet buffers) {
  std::uint32_t bits = 0;
  for (std::uint32_t b = 0; b < static_cast<std::uint32_t>(Buffer::count); ++b)
    if (buffers.has(static_cast<Buffer>(b)))
      bits |= 1u << static_cast<std::uint32_t>(attachment_of(static_cast<Buffer>(b)));
  return bits;
}

// Reads `channels` of an attachment and keeps the first `keep` per pixel.
std::vector<float> read_float(GLuint texture, int w, int h, int keep) {
  auto all = gl::read_texture<float>(texture, w, h, 4);
  std::vector<float> out(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) *
                         static_cast<std::size_t>(keep));
  for (std::size_t p = 0, n = out.size() / static_cast<std::size_t>(keep); p < n; ++p)
    for (int c = 0; c < keep; ++c)
      out[p * static_cast<std::size_t>(keep) + static_cast<std::size_t>(c)] =
          all[4 * p + static_cast<std::size_t>(c)];
  return out;
}

}  // namespace

Attachment attachment_of(Buffer buffer) {
  switch (buffer) {
    case Buffer::depth:
      return Attachment::depth;
    case Buffer::normal:
      return Attachment::normal;
    case Buffer::object_id:
    case Buffer::triangle_id:
      return Attachment::ids;
    case Buffer::object_position:
      return Attachment::position;
    case Buffer::uv:
      return Attachment::uv;
    case Buffer::diffuse:
    case Buffer::albedo:
      return Attachment::shading;
    case Buffer::motion_prev:
      return Attachment::motion_prev;
    case Buffer::motion_next:
      return Attachment::motion_next;
    case Buffer::count:
      break;
  }
  throw RuntimeError("no attachment for this buffer");
}

GLuint GBufferTargets::texture(Buffer buffer) const {
  if (!computed_.has(buffer)) return 0;
  return textures_[static_cast<std::size_t>(attachment_of(buffer))].id();
}

GBufferImages GBufferTargets::read(BufferSet buffers) const {
  GBufferImages images;
  images.width = width_;
  images.height = height_;
  const int w = width_, h = height_;
  auto has = [&](Buffer b) { return buffers.has(b) && computed_.has(b); };
  auto tex = [&](Attachment a) { return textures_[static_cast<std::size_t>(a)].id(); };
  if (has(Buffer::depth)) images.depth = read_float(tex(Attachment::depth), w, h, 1);
  if (has(Buffer::normal)) images.normal = read_float(tex(Attachment::normal), w, h, 3);
  if (has(Buffer::object_id) || has(Buffer::triangle_id)) {
    const auto ids = gl::read_texture<std::uint32_t>(tex(Attachment::ids), w, h, 2);
    const std::size_t n = ids.size() / 2;
    if (has(Buffer::object_id)) images.object_id.resize(n);
    if (has(Buffer::triangle_id)) images.triangle_id.resize(n);
    for (std::size_t p = 0; p < n; ++p) {
      if (has(Buffer::object_id)) images.object_id[p] = ids[2 * p];
      if (has(Buffer::triangle_id)) images.triangle_id[p] = ids[2 * p + 1];
    }
  }
  if (has(Buffer::object_position))
    images.object_position = read_float(tex(Attachment::position), w, h, 3);
  if (has(Buffer::uv)) images.uv = read_float(tex(Attachment::uv), w, h, 2);
  if (has(Buffer::diffuse) || has(Buffer::albedo)) {
    const auto shading = gl::read_texture<float>(tex(Attachment::shading), w, h, 4);
    const std::size_t n = shading.size() / 4;
    if (has(Buffer::diffuse)) {
      images.diffuse.resize(n);
      for (std::size_t p = 0; p < n; ++p) images.diffuse[p] = shading[4 * p + 3];
    }
    if (has(Buffer::albedo)) images.albedo = read_float(tex(Attachment::shading), w, h, 3);
  }
  if (has(Buffer::motion_prev))
    images.motion_prev = read_float(tex(Attachment::motion_prev), w, h, 3);
  if (has(Buffer::motion_next))
    images.motion_next = read_float(tex(Attachment::motion_next), w, h, 3);
  return images;
}

void GBufferPass::allocate(int width, int height, BufferSet wanted) {
  const std::uint32_t attachments = attachments_for(wanted);
  if (width == targets_.width_ && height == targets_.height_ && attachments == attachments_) return;
  targets_ = GBufferTargets();
  targets_.width_ = width;
  targets_.height_ = height;
  std::vector<GLuint> colors;
  for (std::size_t a = 0; a < kAttachments; ++a)
    if ((attachments >> a) & 1u) {
      targets_.textures_[a] = gl::make_texture(kInfo[a].format, width, height);
      colors.push_back(targets_.textures_[a].id());
    }
  targets_.depth_test_ = gl::make_texture(GL_DEPTH_COMPONENT32F, width, height);
  targets_.framebuffer_ = gl::make_framebuffer(colors, targets_.depth_test_.id());
  attachments_ = attachments;
  const bool motion = wanted.has_motion();
  prev_ = Visibility();
  next_ = Visibility();
  if (motion)
    for (Visibility* v : {&prev_, &next_}) {
      v->color = gl::make_texture(GL_RG32F, width, height);
      v->depth = gl::make_texture(GL_DEPTH_COMPONENT32F, width, height);
      v->framebuffer = gl::make_framebuffer({v->color.id()}, v->depth.id());
    }
}

const gl::Program& GBufferPass::program_for(std::uint32_t attachments) {
  for (const auto& [bits, program] : programs_)
    if (bits == attachments) return program;
  std::vector<std::string> defines;
  int location = 0;
  for (std::size_t a = 0; a < kAttachments; ++a)
    if ((attachments >> a) & 1u) {
      defines.push_back(std::string("WANT_") + kInfo[a].define);
      defines.push_back(std::string("LOC_") + kInfo[a].define + " " + std::to_string(location++));
    }
  programs_.emplace_back(attachments, gl::Program("gbuffer", shader_source("gbuffer_vert"),
                                                  shader_source("gbuffer_frag"), defines));
  return programs_.back().second;
}

void GBufferPass::render_visibility(const Scene& scene, const SceneGpu& gpu, double t,
                                    Visibility& target) {
  if (!visibility_program_)
    visibility_program_.emplace("visibility", shader_source("visibility_vert"),
                                shader_source("visibility_frag"));
  const auto& program = *visibility_program_;
  const FramePose pose = pose_at(scene, t);
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer.id());
  const float clear[4] = {0, 0, 0, 0};
  glClearNamedFramebufferfv(target.framebuffer.id(), GL_COLOR, 0, clear);
  const float far = 1.0f;
  glClearNamedFramebufferfv(target.framebuffer.id(), GL_DEPTH, 0, &far);
  program.use();
  program.set("u_projection", to_float(pose.projection));
  for (std::size_t i = 0; i < gpu.size(); ++i) {
    program.set("u_model_view", to_float(pose.view * pose.models[i]));
    program.set("u_object_id", static_cast<unsigned>(i + 1));
    gpu.draw(i);
  }
}

const GBufferTargets& GBufferPass::render(const Scene& scene, const SceneGpu& gpu, double t,
                                          BufferSet wanted) {
  if (wanted.has_motion() && scene.still())
    throw RuntimeError("a still has no motion: motion buffers were requested for scene '" +
                       scene.name + "'");
  const int w = scene.width, h = scene.height;
  allocate(w, h, wanted);
  targets_.computed_ = wanted;
  glViewport(0, 0, w, h);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  const double dt = 1.0 / scene.fps;
  if (wanted.has(Buffer::motion_prev)) render_visibility(scene, gpu, t - dt, prev_);
  if (wanted.has(Buffer::motion_next)) render_visibility(scene, gpu, t + dt, next_);

  const GLuint fbo = targets_.framebuffer_.id();
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  int draw_buffer = 0;
  for (std::size_t a = 0; a < kAttachments; ++a) {
    if (!((attachments_ >> a) & 1u)) continue;
    if (static_cast<Attachment>(a) == Attachment::ids) {
      const GLuint clear[4] = {0, std::numeric_limits<GLuint>::max(), 0, 0};
      glClearNamedFramebufferuiv(fbo, GL_COLOR, draw_buffer, clear);
    } else if (static_cast<Attachment>(a) == Attachment::shading) {
      const float clear[4] = {static_cast<float>(scene.background.x()),
                              static_cast<float>(scene.background.y()),
                              static_cast<float>(scene.background.z()), 1.0f};
      glClearNamedFramebufferfv(fbo, GL_COLOR, draw_buffer, clear);
    } else {
      const float clear[4] = {0, 0, 0, 0};
      glClearNamedFramebufferfv(fbo, GL_COLOR, draw_buffer, clear);
    }
    ++draw_buffer;
  }
  const float far = 1.0f;
  glClearNamedFramebufferfv(fbo, GL_DEPTH, 0, &far);

  const auto& program = program_for(attachments_);
  program.use();
  const FramePose pose = pose_at(scene, t);
  const FramePose before = wanted.has(Buffer::motion_prev) ? pose_at(scene, t - dt) : pose;
  const FramePose after = wanted.has(Buffer::motion_next) ? pose_at(scene, t + dt) : pose;
  program.set("u_projection", to_float(pose.projection));
  program.set("u_light_direction", scene.light.direction.cast<float>().eval());
  program.set("u_light_intensity", static_cast<float>(scene.light.intensity));
  program.set("u_ambient", static_cast<float>(scene.light.ambient));
  program.set("u_lighting", scene.light.enabled ? 1 : 0);
  program.set("u_viewport", Eigen::Vector2f(static_cast<float>(w), static_cast<float>(h)));
  program.set("u_depth_tolerance", 2e-3f);
  program.set("u_visibility_prev", 0);
  program.set("u_visibility_next", 1);
  glBindTextureUnit(0, prev_.color.id());
  glBindTextureUnit(1, next_.color.id());
  for (std::size_t i = 0; i < gpu.size(); ++i) {
    // Model-view in double, rounded once: far from the origin the float product would lose the
    // object's position relative to the eye.
    program.set("u_model_view", to_float(pose.view * pose.models[i]));
    program.set("u_normal_matrix", normal_matrix(pose.models[i]));
    // Products in double, then rounded once: the motion is as exact as float clip space allows.
    program.set("u_prev_mvp", to_float(before.projection * before.view * before.models[i]));
    program.set("u_next_mvp", to_float(after.projection * after.view * after.models[i]));
    program.set("u_object_id", static_cast<unsigned>(i + 1));
    program.set("u_color", scene.objects[i].color.cast<float>().eval());
    gpu.draw(i);
  }
  glBindTextureUnit(0, 0);
  glBindTextureUnit(1, 0);
  gl::check_error("rendering the G-buffer");
  return targets_;
}

}  // namespace percept::render
