#include "percept/core/errors.hpp"
#include "percept/formats/manifest.hpp"
#include "percept/metrics/batch.hpp"

namespace percept::metrics {

std::vector<PairItem> read_pair_items(const std::filesystem::path& manifest) {
  const auto m = formats::read_manifest(manifest);
  const auto folder = manifest.parent_path();
  std::vector<PairItem> items;
  for (std::size_t i = 0; i < m.items.size(); ++i) {
    const auto& item = m.items[i];
    if (item.kind != "pair") continue;
    for (const char* role : {"original", "distorted"})
      if (!item.files.count(role))
        formats::fail(m, "/items/" + std::to_string(i) + "/files",
                      std::string("a pair item needs the file role '") + role + "'");
    items.push_back({item.id, item.group, folder / item.files.at("original").path,
                     folder / item.files.at("distorted").path});
  }
  if (items.empty())
    throw RuntimeError("manifest '" + manifest.string() + "' has no item of kind \"pair\"");
  return items;
}

}  // namespace percept::metrics
