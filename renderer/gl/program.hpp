#pragma once
// A linked GLSL program from embedded sources, with #defines prepended after #version.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gl/objects.hpp"

namespace percept::render::gl {

class Program {
 public:
  Program() = default;
  // Throws RuntimeError with the compiler log, naming the shader.
  Program(const std::string& name, const std::string& vertex, const std::string& fragment,
          const std::vector<std::string>& defines = {});

  GLuint id() const { return id_.id(); }
  void use() const { glUseProgram(id_.id()); }
  GLint location(const char* uniform) const { return glGetUniformLocation(id_.id(), uniform); }

  void set(const char* uniform, int value) const;
  void set(const char* uniform, unsigned value) const;
  void set(const char* uniform, float value) const;
  void set(const char* uniform, const Eigen::Vector2f& value) const;
  void set(const char* uniform, const Eigen::Vector3f& value) const;
  void set(const char* uniform, const Eigen::Matrix3f& value) const;
  void set(const char* uniform, const Eigen::Matrix4f& value) const;

 private:
  ProgramId id_;
};

}  // namespace percept::render::gl
