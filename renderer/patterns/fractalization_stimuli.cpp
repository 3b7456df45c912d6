#include "percept/render/patterns/fractalization_stimuli.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "percept/core/config.hpp"
#include "percept/core/errors.hpp"
#include "percept/core/sha256.hpp"
#include "percept/core/version.hpp"
#include "percept/formats/manifest.hpp"
#include "percept/formats/version.hpp"
#include "percept/render/patterns/contact_sheet.hpp"
#include "percept/render/patterns/image_io.hpp"
#include "percept/render/patterns/random.hpp"

namespace percept::render::patterns {
namespace fs = std::filesystem;
using nlohmann::json;

std::uint64_t set_seed(std::uint64_t seed, int variant) {
  return hash_combine({seed, static_cast<std::uint64_t>(variant), 0x5345'54ull});
}

FractalizationConfig load_fractalization_config(const fs::path& file) {
  const config::Document doc = config::Document::load_file(file);
  config::Node root = doc.root();
  FractalizationConfig c;
  c.study_id = root.string("study_id", "fractalization");
  config::Node stimuli = root.object("stimuli");
  c.size = static_cast<int>(stimuli.integer("size", 512));
  if (c.size < 16 || c.size > 8192) stimuli.fail_at("size", "size must be between 16 and 8192");
  c.bits = static_cast<int>(stimuli.integer("bits", 8));
  if (c.bits != 8 && c.bits != 16) stimuli.fail_at("bits", "bits must be 8 or 16");

  if (auto f = stimuli.optional("fractalization")) {
    if (f->has("scales")) c.fractalization.scales = f->numbers("scales");
    if (f->has("weights")) c.fractalization.weights = f->numbers("weights");
    c.fractalization.blend =
        blend_from_string(f->one_of("blend", {"linear", "variance-preserving"}, "linear"));
    f->one_of("minification", {"area"}, "area");
    try {
      validate(c.fractalization);
    } catch (const std::invalid_argument& e) {
      f->fail(e.what());
    }
    f->finish();
  }
  if (auto p = stimuli.optional("pair")) {
    c.pair_gap = static_cast<int>(p->integer("gap", 16));
    if (c.pair_gap < 0 || c.pair_gap > 1024) p->fail_at("gap", "gap must be between 0 and 1024");
    c.pair_background = static_cast<float>(p->number_in("background", 0.0, 1.0, 1.0));
    p->finish();
  }
  for (config::Node s : stimuli.array("sets")) {
    StimulusSet set;
    set.name = s.string("name");
    // The name is a folder of the output: letters, digits, '-' and '_' only.
    if (set.name.empty() ||
        set.name.find_first_not_of(
            "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_") !=
            std::string::npos)
      s.fail_at("name", "a set name is letters, digits, '-' and '_' (it names a folder)");
    const std::int64_t seed = s.integer("seed");
    if (seed < 0) s.fail_at("seed", "seed must be a non-negative integer");
    set.seed = static_cast<std::uint64_t>(seed);
    set.variant = static_cast<int>(s.integer("variant"));
    if (set.variant != 1 && set.variant != 2)
      s.fail_at("variant", "variant must be 1 (the S1 exemplars) or 2 (the S2 exemplars)");
    for (const StimulusSet& other : c.sets)
      if (other.name == set.name) s.fail_at("name", "set '" + set.name + "' is defined twice");
    s.finish();
    c.sets.push_back(set);
  }
  if (c.sets.empty()) stimuli.fail_at("sets", "a study needs at least one set");
  if (stimuli.has("classes")) {
    std::vector<config::Node> names = stimuli.array("classes");
    for (std::size_t i = 0; i < names.size(); ++i) {
      try {
        c.classes.push_back(class_from_name(names[i].as_string()));
      } catch (const std::invalid_argument& e) {
        names[i].fail(e.what());
      }
    }
  } else {
    c.classes = all_classes();
  }
  if (stimuli.has("textures")) {
    for (config::Node t : stimuli.array("textures")) {
      UserTexture u;
      u.set = t.string("set");
      u.group = t.string("class");
      u.label = t.string("label", u.group);
      u.file = t.string("file");
      if (u.file.is_relative()) u.file = file.parent_path() / u.file;
      u.tileable = t.boolean("tileable");
      bool known = false;
      for (const StimulusSet& s : c.sets) known = known || s.name == u.set;
      if (!known) t.fail_at("set", "set '" + u.set + "' is not one of the study's sets");
      if (!fs::exists(u.file))
        t.fail_at("file", "texture '" + u.file.string() + "' does not exist");
      t.finish();
      c.textures.push_back(u);
    }
  }
  stimuli.finish();
  // The root's other keys (the study protocol) are not ours to refuse.
  json canonical = {{"study_id", c.study_id},
                    {"stimuli", doc.json().at("stimuli")},
                    {"generator", kStimuliGeneratorVersion},
                    {"percept", percept::version()}};
  c.config_hash = sha256_hex(canonical.dump());
  return c;
}

namespace {

struct Item {
  std::string id, label, group, set;
  json attributes;
  std::string inputs_hash;
  // What to build: a gallery texture or a user's file.
  bool gallery = true;
  MediumRequest request;
  UserTexture user;
};

std::string slug(const std::string& text) {
  std::string out;
  for (char ch : text) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '-';
    if (ch >= 'A' && ch <= 'Z')
      out += static_cast<char>(ch - 'A' + 'a');
    else
      out += ok ? ch : '-';
  }
  return out;
}

json fractalization_json(const FractalizeOptions& f) {
  return {{"scales", f.scales},
          {"weights", f.weights},
          {"blend", to_string(f.blend)},
          {"minification", "area"}};
}

std::vector<Item> plan(const FractalizationConfig& c) {
  std::vector<Item> items;
  const json common = {{"generator", kStimuliGeneratorVersion},
                       {"size", c.size},
                       {"bits", c.bits},
                       {"pair", {{"gap", c.pair_gap}, {"background", c.pair_background}}},
                       {"fractalization", fractalization_json(c.fractalization)}};
  for (const StimulusSet& set : c.sets) {
    for (MediumClass medium : c.classes) {
      Item it;
      it.group = class_name(medium);
      it.set = set.name;
      it.id = set.name + "-" + it.group;
      it.label = class_label(medium);
      it.request = {medium, set.variant, c.size,
                    class_seed(set_seed(set.seed, set.variant), medium)};
      it.attributes = {{"set", set.name},
                       {"class", it.group},
                       {"source", "gallery"},
                       {"variant", set.variant},
                       {"seed", set.seed},
                       {"size", c.size},
                       {"fractalization", fractalization_json(c.fractalization)}};
      json inputs = common;
      inputs["item"] = it.attributes;
      it.inputs_hash = sha256_hex(inputs.dump());
      items.push_back(it);
    }
    for (const UserTexture& u : c.textures) {
      if (u.set != set.name) continue;
      Item it;
      it.gallery = false;
      it.user = u;
      it.group = u.group;
      it.set = set.name;
      it.id = set.name + "-" + slug(u.group);
      it.label = u.label;
      it.attributes = {{"set", set.name},
                       {"class", u.group},
                       {"source", "file"},
                       {"tileable", u.tileable},
                       {"fractalization", fractalization_json(c.fractalization)}};
      json inputs = common;
      inputs["item"] = it.attributes;
      inputs["file_sha256"] = sha256_file(u.file);
      it.inputs_hash = sha256_hex(inputs.dump());
      items.push_back(it);
    }
  }
  std::map<std::string, int> seen;
  for (const Item& it : items)
    if (++seen[it.id] > 1)
      throw RuntimeError("two stimuli of the study have the id '" + it.id + "'");
  return items;
}

// The previous build of this item is current when its inputs hash matches and every file is
// there with the hash the manifest recorded.
bool is_current(const formats::ManifestItem* old_item, const Item& it, const fs::path& out) {
  if (!old_item || old_item->attributes.value("inputs_sha256", "") != it.inputs_hash) return false;
  for (const char* role : {"original", "distorted", "pair"}) {
    const auto f = old_item->files.find(role);
    if (f == old_item->files.end()) return false;
    const fs::path path = out / f->second.path;
    if (!fs::is_regular_file(path) || sha256_file(path) != f->second.sha256) return false;
  }
  return true;
}

std::map<std::string, formats::ManifestItem> read_previous_manifest(const fs::path& file) {
  std::map<std::string, formats::ManifestItem> by_id;
  if (!fs::exists(file)) return by_id;
  try {
    for (auto& item : formats::read_manifest(file).items) by_id[item.id] = std::move(item);
  } catch (const std::exception&) {
    by_id.clear();  // unreadable: rebuild everything
  }
  return by_id;
}

}  // namespace

FractalizationBuildResult build_fractalization_stimuli(const FractalizationConfig& c,
                                                       const FractalizationBuildOptions& options) {
  const fs::path out = options.out;
  fs::create_directories(out);
  const fs::path manifest_path = out / "manifest.json";
  const auto previous = options.force ? std::map<std::string, formats::ManifestItem>()
                                      : read_previous_manifest(manifest_path);
  FractalizationBuildResult result;
  const std::vector<Item> plan_items = plan(c);
  const std::size_t n = plan_items.size();
  std::vector<formats::ManifestItem> built_items(n);
  std::vector<char> rebuilt(n, 0);
  std::vector<std::pair<Image, Image>> images(n);  // (original, fractalized) for the sheet
  // Items are independent: build them on a few threads (the outputs do not depend on it).
  auto build_one = [&](std::size_t i) {
    const Item& it = plan_items[i];
    const std::string stem = it.set + "/" + (it.gallery ? it.group : slug(it.group));
    const std::string original = stem + ".png", distorted = stem + "_fractalized.png",
                      pair = stem + "_pair.png";
    formats::ManifestItem item{it.id, it.label, it.group, "pair", it.attributes, {}};
    item.attributes["inputs_sha256"] = it.inputs_hash;
    const auto old = previous.find(it.id);
    if (is_current(old == previous.end() ? nullptr : &old->second, it, out)) {
      item.files = old->second.files;
    } else {
      Image texture = it.gallery ? make_medium(it.request) : read_gray(it.user.file);
      texture = quantized(texture, c.bits);  // fractalize what the participant will see
      FractalizeOptions f = c.fractalization;
      f.addressing = it.gallery || it.user.tileable ? Addressing::periodic : Addressing::mirrored;
      Image fractal = fractalize(texture, f);
      clamp_unit(fractal);
      fractal = quantized(fractal, c.bits);
      write_gray_png(out / original, texture, c.bits);
      write_gray_png(out / distorted, fractal, c.bits);
      write_gray_png(out / pair, side_by_side(texture, fractal, c.pair_gap, c.pair_background),
                     c.bits);
      item.files = {{"original", formats::hashed_file(out, out / original)},
                    {"distorted", formats::hashed_file(out, out / distorted)},
                    {"pair", formats::hashed_file(out, out / pair)}};
      rebuilt[i] = 1;
      if (options.contact_sheet) images[i] = {std::move(texture), std::move(fractal)};
    }
    built_items[i] = std::move(item);
    if (options.tick) options.tick();
  };
  for (const Item& it : plan_items) fs::create_directories(out / it.set);
  unsigned threads = options.threads > 0 ? options.threads : std::thread::hardware_concurrency();
  threads = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(n)));
  std::atomic<std::size_t> next{0};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  auto worker = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      try {
        build_one(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = n;  // stop the others
      }
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  result.manifest_contents = {c.study_id, c.config_hash, formats::version_stamp(), {}, {}};
  auto& items = result.manifest_contents.items;
  for (std::size_t i = 0; i < n; ++i) {
    items.push_back(built_items[i]);
    if (rebuilt[i])
      ++result.built;
    else
      ++result.skipped;
  }
  if (options.contact_sheet && (result.built > 0 || !fs::exists(out / "contact_sheet.png"))) {
    // One row of originals and one of fractalized textures per set, as in thesis Fig. 10.2.
    for (std::size_t i = 0; i < n; ++i) {
      const auto& files = items[i].files;
      if (images[i].first.empty())
        images[i] = {read_gray(out / files.at("original").path),
                     read_gray(out / files.at("distorted").path)};
    }
    std::vector<std::vector<const Image*>> rows;
    for (const StimulusSet& set : c.sets) {
      std::vector<const Image*> top, bottom;
      for (std::size_t i = 0; i < n; ++i) {
        if (plan_items[i].set != set.name) continue;
        top.push_back(&images[i].first);
        bottom.push_back(&images[i].second);
      }
      rows.push_back(top);
      rows.push_back(bottom);
    }
    write_gray_png(out / "contact_sheet.png", contact_sheet(rows, std::min(c.size, 256), 8), 8);
  }
  formats::write_manifest(manifest_path, result.manifest_contents, 2);
  result.manifest = manifest_path;
  return result;
}

}  // namespace percept::render::patterns
