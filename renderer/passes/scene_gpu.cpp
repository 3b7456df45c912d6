#include "passes/scene_gpu.hpp"

#include <cstddef>

namespace percept::render {

FramePose pose_at(const Scene& scene, double t) {
  FramePose pose;
  pose.view = scene.camera.view(t);
  pose.projection = scene.camera.projection(t, scene.aspect());
  for (const auto& object : scene.objects) pose.models.push_back(object.model(t));
  return pose;
}

Eigen::Matrix4f to_float(const Mat4& m) { return m.cast<float>(); }

Eigen::Matrix3f normal_matrix(const Mat4& model) {
  return model.block<3, 3>(0, 0).inverse().transpose().cast<float>();
}

SceneGpu::SceneGpu(const Scene& scene) {
  struct Vertex {
    float position[3], normal[3], uv[2];
  };
  for (const auto& object : scene.objects) {
    const Mesh& mesh = *object.mesh;
    std::vector<Vertex> vertices(mesh.positions.size());
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      for (int k = 0; k < 3; ++k) {
        vertices[i].position[k] = mesh.positions[i][k];
        vertices[i].normal[k] = i < mesh.normals.size() ? mesh.normals[i][k] : 0.0f;
      }
      for (int k = 0; k < 2; ++k) vertices[i].uv[k] = i < mesh.uvs.size() ? mesh.uvs[i][k] : 0.0f;
    }
    GpuMesh gpu;
    GLuint ids[2];
    glCreateBuffers(2, ids);
    gpu.vertices = gl::Buffer(ids[0]);
    gpu.indices = gl::Buffer(ids[1]);
    glNamedBufferStorage(ids[0], static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)),
                         vertices.data(), 0);
    glNamedBufferStorage(ids[1],
                         static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                         mesh.indices.data(), 0);
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    gpu.vao = gl::VertexArray(vao);
    glVertexArrayVertexBuffer(vao, 0, ids[0], 0, sizeof(Vertex));
    glVertexArrayElementBuffer(vao, ids[1]);
    const GLuint offsets[3] = {offsetof(Vertex, position), offsetof(Vertex, normal),
                               offsetof(Vertex, uv)};
    const GLint sizes[3] = {3, 3, 2};
    for (GLuint a = 0; a < 3; ++a) {
      glEnableVertexArrayAttrib(vao, a);
      glVertexArrayAttribFormat(vao, a, sizes[a], GL_FLOAT, GL_FALSE, offsets[a]);
      glVertexArrayAttribBinding(vao, a, 0);
    }
    gpu.index_count = static_cast<GLsizei>(mesh.indices.size());
    meshes_.push_back(std::move(gpu));
  }
  gl::check_error("uploading the scene's meshes");
}

void SceneGpu::draw(std::size_t object) const {
  const auto& mesh = meshes_[object];
  glBindVertexArray(mesh.vao.id());
  glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
}

}  // namespace percept::render
