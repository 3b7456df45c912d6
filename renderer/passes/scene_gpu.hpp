#pragma once
// The scene's meshes on the GPU (positions, normals, uvs, indices; attribute locations 0, 1, 2)
// and the poses of a frame.
#include <vector>

#include <Eigen/Core>

#include "gl/objects.hpp"
#include "percept/render/scene.hpp"

namespace percept::render {

// Camera and object transforms at one instant.
struct FramePose {
  Mat4 view, projection;
  std::vector<Mat4> models;
};
FramePose pose_at(const Scene& scene, double t);

Eigen::Matrix4f to_float(const Mat4& m);
// Inverse transpose of the model's upper 3x3 (normals to world space).
Eigen::Matrix3f normal_matrix(const Mat4& model);

class SceneGpu {
 public:
  explicit SceneGpu(const Scene& scene);
  std::size_t size() const { return meshes_.size(); }
  // One draw call per object, so gl_PrimitiveID is the triangle's index in its mesh.
  void draw(std::size_t object) const;

 private:
  struct GpuMesh {
    gl::VertexArray vao;
    gl::Buffer vertices, indices;
    GLsizei index_count = 0;
  };
  std::vector<GpuMesh> meshes_;
};

}  // namespace percept::render
