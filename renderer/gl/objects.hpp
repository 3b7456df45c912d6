#pragma once
// Move-only owners of GL objects, and the framebuffer/texture helpers the passes share.
#include <string>
#include <utility>
#include <vector>

#include "gl/gl.hpp"

namespace percept::render::gl {

template <void (*Delete)(GLuint)>
class Handle {
 public:
  Handle() = default;
  explicit Handle(GLuint id) : id_(id) {}
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }
  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  void reset() {
    if (id_) Delete(id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
};

void delete_texture(GLuint id);
void delete_buffer(GLuint id);
void delete_vertex_array(GLuint id);
void delete_framebuffer(GLuint id);
void delete_program(GLuint id);

using Texture = Handle<delete_texture>;
using Buffer = Handle<delete_buffer>;
using VertexArray = Handle<delete_vertex_array>;
using Framebuffer = Handle<delete_framebuffer>;
using ProgramId = Handle<delete_program>;

// A 2D texture with immutable storage, nearest filtering, clamped.
Texture make_texture(GLenum internal_format, int width, int height);

// A framebuffer with `colors` at attachments 0..n-1 (draw buffers set) and an optional depth
// texture; throws RuntimeError when incomplete.
Framebuffer make_framebuffer(const std::vector<GLuint>& colors, GLuint depth);

// Throws RuntimeError("<what>: GL error 0x....") when glGetError reports one.
void check_error(const std::string& what);

// An empty VAO for full-screen triangles (gl_VertexID based).
VertexArray make_empty_vertex_array();

}  // namespace percept::render::gl
