// OBJ through tinyobjloader, after a line-by-line check of the statements we rely on so that a
// malformed file is refused with its file name and line (tinyobjloader skips many errors).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <tiny_obj_loader.h>

#include "percept/core/errors.hpp"
#include "percept/render/mesh.hpp"

namespace percept::render {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, int line, const std::string& message) {
  throw RuntimeError("OBJ file " + file.string() + ":" + std::to_string(line) + ": " + message);
}

bool parse_number(const std::string& word, double& value) {
  const char* end = word.data() + word.size();
  auto [ptr, ec] = std::from_chars(word.data(), end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

// Checks v/vt/vn coordinates and that face indices refer to elements defined so far.
void validate(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw RuntimeError("OBJ file " + file.string() + " cannot be read");
  long counts[3] = {0, 0, 0};  // v, vt, vn
  std::string text;
  int line = 0, faces = 0;
  while (std::getline(in, text)) {
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    std::istringstream words(text);
    std::string keyword;
    if (!(words >> keyword) || keyword[0] == '#') continue;
    if (keyword == "v" || keyword == "vt" || keyword == "vn") {
      const std::size_t need = keyword == "vt" ? 2 : 3;
      std::string word;
      std::size_t count = 0;
      double value = 0;
      while (words >> word) {
        if (!parse_number(word, value)) fail(file, line, "'" + word + "' is not a finite number");
        ++count;
      }
      if (count < need)
        fail(file, line, "'" + keyword + "' needs " + std::to_string(need) + " numbers");
      ++counts[keyword == "v" ? 0 : keyword == "vt" ? 1 : 2];
    } else if (keyword == "f") {
      std::string vertex;
      int corners = 0;
      while (words >> vertex) {
        ++corners;
        std::size_t start = 0;
        for (int slot = 0; slot < 3 && start <= vertex.size(); ++slot) {
          const std::size_t slash = std::min(vertex.find('/', start), vertex.size());
          const std::string part = vertex.substr(start, slash - start);
          start = slash + 1;
          if (part.empty()) {
            if (slot == 0) fail(file, line, "face corner '" + vertex + "' has no vertex index");
            continue;
          }
          long index = 0;
          auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), index);
          if (ec != std::errc() || ptr != part.data() + part.size() || index == 0)
            fail(file, line, "face corner '" + vertex + "' is not a valid index");
          const long resolved = index > 0 ? index : counts[slot] + 1 + index;
          if (resolved < 1 || resolved > counts[slot])
            fail(file, line, "face corner '" + vertex + "' refers to a missing element");
          if (slash >= vertex.size()) break;
        }
      }
      if (corners < 3) fail(file, line, "a face needs at least three corners");
      ++faces;
    }
  }
  if (faces == 0) fail(file, line, "the file has no faces");
}

}  // namespace

Mesh load_obj(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file))
    throw RuntimeError("OBJ file " + file.string() + " does not exist");
  validate(file);
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  config.mtl_search_path = file.parent_path().string();
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(file.string(), config))
    throw RuntimeError("OBJ file " + file.string() + ": " + reader.Error());
  const auto& attrib = reader.GetAttrib();
  Mesh mesh;
  bool has_normals = true;
  for (const auto& shape : reader.GetShapes()) {
    const auto first = mesh.triangle_count();
    for (const auto& index : shape.mesh.indices) {
      const auto v = static_cast<std::size_t>(index.vertex_index);
      mesh.positions.emplace_back(attrib.vertices[3 * v], attrib.vertices[3 * v + 1],
                                  attrib.vertices[3 * v + 2]);
      if (index.normal_index >= 0) {
        const auto n = static_cast<std::size_t>(index.normal_index);
        mesh.normals.emplace_back(attrib.normals[3 * n], attrib.normals[3 * n + 1],
                                  attrib.normals[3 * n + 2]);
      } else {
        has_normals = false;
      }
      if (index.texcoord_index >= 0) {
        const auto t = static_cast<std::size_t>(index.texcoord_index);
        mesh.uvs.emplace_back(attrib.texcoords[2 * t], attrib.texcoords[2 * t + 1]);
      } else {
        mesh.uvs.emplace_back(0.0f, 0.0f);
      }
      mesh.indices.push_back(static_cast<std::uint32_t>(mesh.indices.size()));
    }
    mesh.parts.push_back({shape.name, first, mesh.triangle_count() - first});
  }
  if (!has_normals) {
    // Without normals in the file: faceted normals (every corner is its own vertex here).
    compute_normals(mesh);
  }
  return mesh;
}

}  // namespace percept::render
