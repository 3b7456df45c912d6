#include "../common/manifest.hpp"
#include "percept/core/config.hpp"
#include "percept/core/errors.hpp"
#include "percept/metrics/batch.hpp"

namespace percept::metrics {
namespace {

std::filesystem::path file_role(config::Node& files, const std::string& role,
                                const std::filesystem::path& folder) {
  if (!files.has(role)) files.fail("a pair item needs the file role '" + role + "'");
  auto file = files.object(role);
  return folder / file.string("path");
}

}  // namespace

std::vector<PairItem> read_pair_items(const std::filesystem::path& manifest) {
  const auto doc = open_manifest(manifest);
  auto root = doc.root();
  const auto folder = manifest.parent_path();
  std::vector<PairItem> items;
  for (auto item : root.array("items")) {
    if (item.string("kind") != "pair") continue;
    PairItem pair;
    pair.id = item.string("id");
    pair.group = item.string("group", "");
    auto files = item.object("files");
    pair.original = file_role(files, "original", folder);
    pair.distorted = file_role(files, "distorted", folder);
    items.push_back(std::move(pair));
  }
  if (items.empty())
    throw RuntimeError("manifest '" + manifest.string() + "' has no item of kind \"pair\"");
  return items;
}

}  // namespace percept::metrics
