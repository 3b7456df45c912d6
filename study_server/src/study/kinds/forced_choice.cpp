// forced_choice: a two-alternative forced choice (2AFC). Pairs of items, each shown side by
// side; the participant picks one of each pair. Its study.json keys: criterion, either items
// (every pair of them once) or pairs (explicit [a, b] pairs), shuffle (per participant: the
// order of the pairs and which item of a pair is on the left; default true), practice.
// Stored answer: [{"left": id, "right": id, "chosen": id}, ...] in the order shown.
#include <algorithm>
#include <array>
#include <set>

#include "kind_support.hpp"
#include "percept/server/store.hpp"

namespace percept::server::kinds {
namespace {

using Pair = std::array<std::string, 2>;

struct ForcedChoiceSpec {
  std::vector<Pair> pairs;  // as the study lists them
};

// A still or a video of the manifest (what the page shows side by side).
void check_item(const Study& study, const config::Node& at, const std::string& id) {
  const auto it = study.stimuli.find(id);
  if (it == study.stimuli.end()) at.fail("unknown item '" + id + "'");
  if (it->second.kind != "still" && it->second.kind != "video")
    at.fail("item '" + id + "' is a " + it->second.kind + "; a choice shows stills or videos");
}

nlohmann::json to_json(const std::vector<Pair>& pairs) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : pairs) out.push_back({p[0], p[1]});
  return out;
}
// [[a, b], ...] as the study lists them.
nlohmann::json as_listed(const Task& task) {
  return to_json(std::any_cast<const ForcedChoiceSpec&>(task.spec).pairs);
}

class ForcedChoiceKind : public TaskKind {
 public:
  std::string_view name() const override { return "forced_choice"; }
  std::string_view answer_key() const override { return "choices"; }

  void parse(config::Node& t, Task& task, const Study& study) const override {
    task.criterion = t.string("criterion");
    task.shuffle = t.boolean("shuffle", true);
    task.practice = t.boolean("practice", false);
    if (t.has("items") == t.has("pairs"))
      t.fail("a forced_choice task needs either \"items\" (every pair of them) or \"pairs\"");
    ForcedChoiceSpec spec;
    if (t.has("items")) {
      for (auto n : t.array("items")) {
        const std::string id = n.as_string();
        check_item(study, n, id);
        if (std::find(task.items.begin(), task.items.end(), id) != task.items.end())
          n.fail("item '" + id + "' appears twice");
        task.items.push_back(id);
      }
      if (task.items.size() < 2) t.fail_at("items", "a choice needs at least two items");
      for (std::size_t a = 0; a < task.items.size(); ++a)
        for (std::size_t b = a + 1; b < task.items.size(); ++b)
          spec.pairs.push_back({task.items[a], task.items[b]});
    } else {
      std::set<std::pair<std::string, std::string>> seen;
      for (auto p : t.array("pairs")) {
        if (!p.is_array() || p.json().size() != 2)
          p.fail("a pair must be an array of two item ids");
        Pair pair;
        for (std::size_t k = 0; k < 2; ++k) {
          if (!p.json()[k].is_string()) p.fail("a pair must be an array of two item ids");
          pair[k] = p.json()[k].get<std::string>();
          check_item(study, p, pair[k]);
        }
        if (pair[0] == pair[1]) p.fail("a pair needs two different items");
        if (!seen.insert(std::minmax(pair[0], pair[1])).second)
          p.fail("the pair of '" + pair[0] + "' and '" + pair[1] + "' appears twice");
        for (const auto& id : pair)
          if (std::find(task.items.begin(), task.items.end(), id) == task.items.end())
            task.items.push_back(id);
        spec.pairs.push_back(pair);
      }
      if (spec.pairs.empty()) t.fail_at("pairs", "a choice needs at least one pair");
    }
    task.spec = std::move(spec);
  }

  // [[left, right], ...]: with shuffle, the pairs in a random order, each on random sides.
  nlohmann::json assign(const Task& task, const nlohmann::json&,
                        std::mt19937_64& rng) const override {
    std::vector<Pair> pairs = std::any_cast<const ForcedChoiceSpec&>(task.spec).pairs;
    if (task.shuffle) {
      std::shuffle(pairs.begin(), pairs.end(), rng);
      for (auto& p : pairs)
        if (rng() & 1) std::swap(p[0], p[1]);
    }
    return to_json(pairs);
  }

  // The items (once each, as served) and the pairs in the participant's order, by opaque id.
  void page(const Task& task, const nlohmann::json& order, const PageContext& ctx,
            nlohmann::json& t) const override {
    const nlohmann::json shown = order.is_array() ? order : as_listed(task);
    nlohmann::json items = nlohmann::json::array(), pairs = nlohmann::json::array();
    std::set<std::string> listed;
    for (const auto& p : shown) {
      nlohmann::json pair = nlohmann::json::array();
      for (const auto& id : p) {
        const nlohmann::json served = ctx.item_json(id.get<std::string>());
        if (listed.insert(id.get<std::string>()).second) items.push_back(served);
        pair.push_back(served["id"]);
      }
      pairs.push_back(std::move(pair));
    }
    t["items"] = items;
    t["pairs"] = pairs;
    t["criterion"] = task.criterion;
  }

  // `answer`: the id chosen of each pair, in the order shown.
  nlohmann::json check(const Task&, const nlohmann::json& shown,
                       const nlohmann::json& answer) const override {
    if (!answer.is_array()) bad("'choices' must be an array of item ids, one per pair");
    if (answer.size() != shown.size())
      invalid("'choices' must hold one choice per pair (" + std::to_string(answer.size()) +
              " for " + std::to_string(shown.size()) + " pairs)");
    nlohmann::json out = nlohmann::json::array();
    for (std::size_t i = 0; i < answer.size(); ++i) {
      const std::string at = "choices[" + std::to_string(i) + "]";
      if (!answer[i].is_string()) bad(at + " must be an item id");
      const std::string chosen = answer[i].get<std::string>();
      const auto& pair = shown[i];
      if (!pair.is_array() || pair.size() != 2)  // a presentation this kind did not draw
        invalid("this participant was shown no pair " + std::to_string(i + 1));
      if (chosen != pair[0] && chosen != pair[1])
        invalid(cat(
            {at, ": '", chosen.substr(0, 64), "' is not an item of pair ", std::to_string(i + 1)}));
      out.push_back({{"left", pair[0]}, {"right", pair[1]}, {"chosen", chosen}});
    }
    return out;
  }

  nlohmann::json unblind(const nlohmann::json& canonical,
                         const std::function<std::string(const std::string&, const std::string&)>&
                             real) const override {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& c : canonical) {
      nlohmann::json r = nlohmann::json::object();
      for (const char* key : {"left", "right", "chosen"})
        r[key] = real(c[key].get<std::string>(), "item");
      out.push_back(std::move(r));
    }
    return out;
  }

  // A trial, beside the rankings, with its choices.
  void export_json(const StoredTrial& t, formats::responses::Trial common,
                   ExportLists& lists) const override {
    common.fields["criterion"] = t.criterion;
    common.fields["choices"] = t.answer;
    lists.trials.push_back(std::move(common));
  }

  // One row per pair: the chosen item, field "LEFT;RIGHT" (as shown), value the side chosen.
  void csv_rows(const StoredTrial& t,
                const std::function<void(const CsvRow&)>& row) const override {
    for (const auto& c : t.answer) {
      const std::string left = c.value("left", ""), right = c.value("right", "");
      const std::string chosen = c.value("chosen", "");
      row({chosen, "", "", "choice", left + ";" + right, chosen == left ? "left" : "right"});
    }
  }
};

}  // namespace

const TaskKind& forced_choice_kind() {
  static const ForcedChoiceKind kind;
  return kind;
}

}  // namespace percept::server::kinds
