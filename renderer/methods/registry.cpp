#include "methods/registry.hpp"

#include "percept/core/errors.hpp"
#include "percept/formats/method_labels.hpp"

namespace percept::render {

std::unique_ptr<Method> make_plain_method(config::Node& params, const Scene& scene);
std::unique_ptr<Method> make_shower_door_method(config::Node& params, const Scene& scene);
std::unique_ptr<Method> make_texture_mapping_method(config::Node& params, const Scene& scene);
std::unique_ptr<Method> make_solid_texture_method(config::Node& params, const Scene& scene);
std::unique_ptr<Method> make_dynamic_2d_method(config::Node& params, const Scene& scene);
std::unique_ptr<Method> make_npr_gabor_method(config::Node& params, const Scene& scene);
std::unique_ptr<Method> make_advection_method(config::Node& params, const Scene& scene);

const std::vector<MethodInfo>& methods() {
  // One line per method; the stylization methods of issue #6 go here.
  static const std::vector<MethodInfo> table = {
      {"plain", "Gouraud-shaded base colours (Lambert + ambient), the baseline", make_plain_method},
      {"shower_door", "the 2D pattern fixed in screen space, masked by the objects",
       make_shower_door_method},
      {"texture_mapping", "the 2D pattern through the mesh uvs, mipmapped",
       make_texture_mapping_method},
      {"solid_texture", "dynamic solid textures: four object-space octaves cycling with depth",
       make_solid_texture_method},
      {"dynamic_2d", "the 2D pattern moved by each object's least-squares screen similarity",
       make_dynamic_2d_method},
      {"npr_gabor", "NPR Gabor noise: screen-space kernels at surface points, splatted",
       make_npr_gabor_method},
      {"advection", "bidirectional texture advection along the exact motion vectors",
       make_advection_method},
  };
  return table;
}

namespace {

const MethodInfo* find(const std::string& name) {
  for (const auto& info : methods())
    if (info.name == name) return &info;
  return nullptr;
}

std::string known() {
  std::string names;
  for (const auto& info : methods()) names += (names.empty() ? "" : ", ") + info.name;
  return names;
}

}  // namespace

std::string method_label(const std::string& name) {
  return std::string(formats::method_label(name).value_or(name));
}

void validate_method(const std::string& name, config::Node& node, const Scene& scene) {
  const auto* info = find(name);
  if (!info) node.fail_at("name", "unknown method '" + name + "'; known methods: " + known());
  info->create(node, scene);
  node.finish();
}

std::unique_ptr<Method> create_method(const MethodSpec& spec, const Scene& scene) {
  const auto* info = find(spec.name);
  if (!info) throw RuntimeError("unknown method '" + spec.name + "'");
  auto document = config::Document::parse(spec.params.dump(), "method " + spec.where);
  auto node = document.root();
  auto method = info->create(node, scene);
  node.finish();
  return method;
}

}  // namespace percept::render
