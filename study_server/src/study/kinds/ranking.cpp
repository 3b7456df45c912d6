// The ranking kinds: column_ranking (chapter 10: pairs into columns, ties allowed up to
// max_per_column) and row_ranking (chapter 11: a strict order of the items in a row). Their
// study.json keys: criterion, items, shuffle, max_per_column, ends, practice, catch, examples.
#include <algorithm>
#include <map>
#include <set>

#include "kind_support.hpp"
#include "percept/server/kinds/ranking.hpp"
#include "percept/server/store.hpp"
#include "percept/server/validation.hpp"

namespace percept::server::kinds {
namespace {

// "catch": {"expected": [["a"], ["b", "c"]], "tolerance": 0}: a ranking over every item.
CatchTrial read_catch(config::Node node, const Task& task) {
  CatchTrial out;
  std::set<std::string> seen;
  for (auto group : node.array("expected")) {
    if (!group.is_array() || group.json().empty())
      node.fail_at("expected", "each group must be a non-empty array of item ids");
    std::vector<std::string> ids;
    for (const auto& id : group.json()) {
      if (!id.is_string()) node.fail_at("expected", "item ids must be strings");
      const std::string s = id.get<std::string>();
      if (std::find(task.items.begin(), task.items.end(), s) == task.items.end())
        node.fail_at("expected", "'" + s + "' is not an item of this task");
      if (!seen.insert(s).second) node.fail_at("expected", "item '" + s + "' appears twice");
      ids.push_back(s);
    }
    out.expected.push_back(std::move(ids));
  }
  if (seen.size() != task.items.size())
    node.fail_at("expected", "the expected order must place every item of the task once");
  const std::int64_t tolerance = node.integer("tolerance", 0);
  if (tolerance < 0 || tolerance > 1000000) node.fail_at("tolerance", "must be 0 or more");
  out.tolerance = static_cast<int>(tolerance);
  node.finish();
  return out;
}

// The ranking-task keys of docs/formats.md: ends, practice, catch, examples.
void read_ranking_extras(const Study& study, Task& task, RankingSpec& spec, config::Node& t) {
  if (!t.has("ends"))
    t.fail_at("ends", "a ranking task needs \"ends\": {\"first\": {...}, \"last\": {...}}");
  auto ends = t.object("ends");
  spec.end_first = read_text(ends.object("first"), study.languages);
  spec.end_last = read_text(ends.object("last"), study.languages);
  ends.finish();
  task.practice = t.boolean("practice", false);
  if (auto c = t.optional("catch")) spec.catch_trial = read_catch(*c, task);
  if (t.has("examples"))
    for (auto e : t.array("examples")) {
      Example ex;
      ex.item = e.string("item");
      const auto it = study.stimuli.find(ex.item);
      if (it == study.stimuli.end()) e.fail_at("item", "unknown item '" + ex.item + "'");
      if (it->second.kind != "still") e.fail_at("item", "an example must be a still item");
      ex.caption = read_text(e.object("caption"), study.languages);
      e.finish();
      spec.examples.push_back(std::move(ex));
    }
}

class RankingKind : public TaskKind {
 public:
  explicit RankingKind(bool columns) : columns_(columns) {}
  std::string_view name() const override { return columns_ ? "column_ranking" : "row_ranking"; }
  std::string_view answer_key() const override { return "ranking"; }
  bool ranks_items() const override { return true; }

  void parse(config::Node& t, Task& task, const Study& study) const override {
    task.criterion = t.string("criterion");
    task.items = read_strings(t, "items");
    task.shuffle = t.boolean("shuffle", true);
    RankingSpec spec;
    if (columns_) spec.max_per_column = static_cast<int>(t.integer("max_per_column", 3));
    if (spec.max_per_column < 1) t.fail_at("max_per_column", "must be at least 1");
    if (task.items.size() < 2) t.fail_at("items", "a ranking needs at least two items");
    std::set<std::string> seen;
    for (const auto& id : task.items) {
      if (!study.stimuli.count(id)) t.fail_at("items", "unknown item '" + id + "'");
      if (!seen.insert(id).second) t.fail_at("items", "item '" + id + "' appears twice");
    }
    read_ranking_extras(study, task, spec, t);
    task.spec = std::move(spec);
  }

  // The criterion and which end is which, in English where the study has it.
  void dashboard(const Task& task, nlohmann::json& t) const override {
    const auto& spec = spec_of<RankingSpec>(task);
    t["criterion"] = task.criterion;
    // z > 0: ranked nearer the first position, whose words the study gives.
    t["direction"] = {{"positive_z", "ranked first"},
                      {"first", text_in(spec.end_first, "en")},
                      {"last", text_in(spec.end_last, "en")}};
  }

  nlohmann::json assign(const Task& task, const nlohmann::json&,
                        std::mt19937_64& rng) const override {
    std::vector<std::string> order = task.items;
    if (task.shuffle) std::shuffle(order.begin(), order.end(), rng);
    return order;
  }

  void page(const Task& task, const nlohmann::json& order, const PageContext& ctx,
            nlohmann::json& t) const override {
    const std::string& lang = ctx.language;
    const auto& spec = spec_of<RankingSpec>(task);
    nlohmann::json list = nlohmann::json::array();
    for (const auto& id : order.is_array() ? id_list(order) : task.items)
      list.push_back(ctx.item_json(id));
    t["items"] = list;
    t["criterion"] = task.criterion;
    t["max_per_column"] = columns_ ? spec.max_per_column : 1;
    t["ends"] = {{"first", text_in(spec.end_first, lang)}, {"last", text_in(spec.end_last, lang)}};
    nlohmann::json examples = nlohmann::json::array();
    for (const auto& ex : spec.examples) {
      const nlohmann::json still = ctx.item_json(ex.item);
      nlohmann::json e = {{"image", still["files"]["image"]},
                          {"caption", text_in(ex.caption, lang)}};
      if (still.contains("width")) {
        e["width"] = still["width"];
        e["height"] = still["height"];
      }
      examples.push_back(e);
    }
    t["examples"] = examples;
  }

  nlohmann::json check(const Task& task, const nlohmann::json& shown,
                       const nlohmann::json& ranking) const override {
    if (!ranking.is_array()) bad("'ranking' must be an array of groups of item ids");
    const std::vector<std::string> items = id_list(shown);
    const std::set<std::string> expected(items.begin(), items.end());
    std::set<std::string> seen;
    const std::size_t max_group =
        columns_ ? static_cast<std::size_t>(spec_of<RankingSpec>(task).max_per_column) : 1;
    nlohmann::json out = nlohmann::json::array();
    for (const auto& group : ranking) {
      if (!group.is_array()) bad("each group of 'ranking' must be an array of item ids");
      if (group.empty()) invalid("each group of 'ranking' must hold at least one item");
      if (group.size() > max_group)
        invalid(!columns_ ? "this task needs a strict order: one item per position"
                          : "at most " + std::to_string(max_group) + " items may share a column");
      nlohmann::json g = nlohmann::json::array();
      for (const auto& id : group) {
        if (!id.is_string()) bad("item ids must be strings");
        const std::string s = id.get<std::string>();
        if (!expected.count(s))
          invalid(cat({"'", s.substr(0, 64), "' is not an item of this task"}));
        if (!seen.insert(s).second)
          invalid(cat({"item '", s.substr(0, 64), "' appears more than once"}));
        g.push_back(s);
      }
      out.push_back(std::move(g));
    }
    if (seen.size() != expected.size())
      invalid("the ranking must place every item of the task (" + std::to_string(seen.size()) +
              " of " + std::to_string(expected.size()) + " placed)");
    return out;
  }

  nlohmann::json unblind(const nlohmann::json& canonical,
                         const std::function<std::string(const std::string&, const std::string&)>&
                             real) const override {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& group : canonical) {
      nlohmann::json g = nlohmann::json::array();
      for (const auto& id : group) g.push_back(real(id.get<std::string>(), "item"));
      out.push_back(std::move(g));
    }
    return out;
  }

  // The ends in the study's first language, and a catch trial's result.
  void stored_info(const Task& task, const nlohmann::json& answer, const std::string& lang,
                   nlohmann::json& info) const override {
    const auto& spec = spec_of<RankingSpec>(task);
    info["ends"] = {{"first", text_in(spec.end_first, lang)},
                    {"last", text_in(spec.end_last, lang)}};
    if (const auto& c = spec.catch_trial) {
      const int discordant = discordant_pairs(c->expected, answer);
      info["catch"] = {{"passed", discordant <= c->tolerance},
                       {"discordant_pairs", discordant},
                       {"tolerance", c->tolerance}};
    }
  }

  void export_json(const StoredTrial& t, formats::responses::Trial common,
                   ExportLists& lists) const override {
    common.fields["criterion"] = t.criterion;
    common.fields["ranking"] = t.answer;
    if (t.task_info.contains("ends")) common.fields["ends"] = t.task_info["ends"];
    if (t.task_info.contains("catch")) common.fields["catch"] = t.task_info["catch"];
    lists.trials.push_back(std::move(common));
  }

  // One row per ranked item: its position and the items tied with it.
  void csv_rows(const StoredTrial& t,
                const std::function<void(const CsvRow&)>& row) const override {
    int rank_position = 0;
    for (const auto& group : t.answer) {
      ++rank_position;
      for (const auto& item : group) {
        std::string tied;
        for (const auto& other : group)
          if (other != item) {
            if (!tied.empty()) tied += ';';
            tied += other.get<std::string>();
          }
        row({item.get<std::string>(), std::to_string(rank_position), tied, "ranking", "", ""});
      }
    }
  }

 private:
  bool columns_;
};

}  // namespace

const TaskKind& column_ranking_kind() {
  static const RankingKind kind(true);
  return kind;
}
const TaskKind& row_ranking_kind() {
  static const RankingKind kind(false);
  return kind;
}

}  // namespace percept::server::kinds

namespace percept::server {

// The catch trial's check (validation.hpp), with the kind that runs it.
int discordant_pairs(const std::vector<std::vector<std::string>>& expected,
                     const nlohmann::json& answer) {
  std::map<std::string, std::size_t> rank;  // item → its group in the answer
  for (std::size_t g = 0; g < answer.size(); ++g)
    for (const auto& id : answer[g]) rank[id.get<std::string>()] = g;
  int discordant = 0;
  for (std::size_t a = 0; a < expected.size(); ++a)
    for (std::size_t b = a + 1; b < expected.size(); ++b)
      for (const auto& lower : expected[a])
        for (const auto& higher : expected[b]) {
          const auto l = rank.find(lower), h = rank.find(higher);
          if (l != rank.end() && h != rank.end() && l->second > h->second) ++discordant;
        }
  return discordant;
}

}  // namespace percept::server
