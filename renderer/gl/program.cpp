#include "gl/program.hpp"

#include "percept/core/errors.hpp"

namespace percept::render::gl {
namespace {

// Inserts the defines after the #version line (which must stay first).
std::string with_defines(const std::string& source, const std::vector<std::string>& defines) {
  const auto end_of_version = source.find('\n');
  std::string out = source.substr(0, end_of_version + 1);
  for (const auto& define : defines) out += "#define " + define + "\n";
  out += "#line 2\n";
  out += source.substr(end_of_version + 1);
  return out;
}

GLuint compile(const std::string& name, GLenum stage, const std::string& source) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    throw RuntimeError("shader '" + name + "' (" +
                       (stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
                       ") does not compile: " + log);
  }
  return shader;
}

}  // namespace

Program::Program(const std::string& name, const std::string& vertex, const std::string& fragment,
                 const std::vector<std::string>& defines) {
  const GLuint vs = compile(name, GL_VERTEX_SHADER, with_defines(vertex, defines));
  GLuint fs = 0;
  try {
    fs = compile(name, GL_FRAGMENT_SHADER, with_defines(fragment, defines));
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  id_ = ProgramId(glCreateProgram());
  glAttachShader(id_.id(), vs);
  glAttachShader(id_.id(), fs);
  glLinkProgram(id_.id());
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(id_.id(), GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint length = 0;
    glGetProgramiv(id_.id(), GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
    glGetProgramInfoLog(id_.id(), length, nullptr, log.data());
    throw RuntimeError("shader '" + name + "' does not link: " + log);
  }
}

void Program::set(const char* uniform, int value) const {
  glProgramUniform1i(id(), location(uniform), value);
}
void Program::set(const char* uniform, unsigned value) const {
  glProgramUniform1ui(id(), location(uniform), value);
}
void Program::set(const char* uniform, float value) const {
  glProgramUniform1f(id(), location(uniform), value);
}
void Program::set(const char* uniform, const Eigen::Vector2f& value) const {
  glProgramUniform2fv(id(), location(uniform), 1, value.data());
}
void Program::set(const char* uniform, const Eigen::Vector3f& value) const {
  glProgramUniform3fv(id(), location(uniform), 1, value.data());
}
void Program::set(const char* uniform, const Eigen::Matrix3f& value) const {
  glProgramUniformMatrix3fv(id(), location(uniform), 1, GL_FALSE, value.data());
}
void Program::set(const char* uniform, const Eigen::Matrix4f& value) const {
  glProgramUniformMatrix4fv(id(), location(uniform), 1, GL_FALSE, value.data());
}

}  // namespace percept::render::gl
