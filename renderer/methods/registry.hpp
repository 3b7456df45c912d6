#pragma once
// Methods by name. A factory reads its parameters from a config::Node (so errors carry the JSON
// path) and must not touch GL: creation happens while parsing the scene, GL in prepare().
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "methods/method.hpp"
#include "percept/core/config.hpp"

namespace percept::render {

using MethodFactory = std::function<std::unique_ptr<Method>(config::Node& params, const Scene&)>;

struct MethodInfo {
  std::string name;
  std::string description;
  MethodFactory create;
};

// The built-in methods (methods/registry.cpp lists them).
const std::vector<MethodInfo>& methods();

// The label of a built-in method, or the name itself for one this registry does not know.
std::string method_label(const std::string& name);

// Checks the name and the parameters (finishing the node); throws ConfigError with the path.
void validate_method(const std::string& name, config::Node& node, const Scene& scene);

// Creates the method of a parsed scene's entry.
std::unique_ptr<Method> create_method(const MethodSpec& spec, const Scene& scene);

}  // namespace percept::render
