#pragma once
// Triangle meshes in their undeformed object space. A triangle's id is its index in `indices`/3,
// which is also gl_PrimitiveID in the G-buffer pass (one draw per mesh), so ids are exact.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace percept::render {

struct MeshPart {
  std::string name;
  std::uint32_t first_triangle = 0;
  std::uint32_t triangle_count = 0;
};

// Analytic solid for "is this point inside?" (camera-inside checks); none for open meshes.
enum class Solid { none, sphere, box, cylinder };

struct Mesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  std::vector<Eigen::Vector2f> uvs;
  std::vector<std::uint32_t> indices;  // three per triangle
  std::vector<MeshPart> parts;         // named triangle ranges (e.g. pitcher body/spout/handle)
  Solid solid = Solid::none;
  Eigen::Vector3f solid_size = Eigen::Vector3f::Zero();  // radius / half extents / (r, h/2, r)

  std::uint32_t triangle_count() const { return static_cast<std::uint32_t>(indices.size() / 3); }
  // Triangles whose area is below 1e-12 of the squared bounding-box diagonal.
  std::uint32_t degenerate_triangle_count() const;
  // True when the object-space point lies strictly inside the analytic solid.
  bool contains(const Eigen::Vector3f& point) const;
  // Appends `other`, offsetting its indices; records it as a part called `name`.
  void append(const Mesh& other, const std::string& name);
};

// Area-weighted vertex normals; degenerate triangles contribute nothing, and a vertex that only
// touches degenerate triangles gets +z.
void compute_normals(Mesh& mesh);

// Procedural meshes, y up, centred on the origin unless said otherwise.
Mesh make_sphere(double radius, int segments, int rings);
Mesh make_plane(double width, double depth, int subdivisions);  // in xz, normal +y
Mesh make_box(const Eigen::Vector3d& size);
Mesh make_cylinder(double radius, double height, int segments, bool caps);
// Surface of revolution about y of a profile of (radius, height) points; u around, v along.
Mesh make_lathe(const std::vector<Eigen::Vector2d>& profile, int segments);
// A tube of varying radius along a smooth path (Catmull-Rom through `points`), open ends.
Mesh make_sweep(const std::vector<Eigen::Vector3d>& points, double radius_start, double radius_end,
                int path_samples, int ring_segments);
// The study's pitcher: a hollow lathe body (height 1, standing on y = 0) with a spout on +x and
// a handle on −x, as parts "body", "spout", "handle". `detail` scales the tessellation.
Mesh make_pitcher(int detail);

// Loads a Wavefront OBJ (triangulated by tinyobjloader); a missing or malformed file throws
// RuntimeError naming the file and line.
Mesh load_obj(const std::filesystem::path& file);

}  // namespace percept::render
