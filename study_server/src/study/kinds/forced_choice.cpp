// forced_choice: a two-alternative forced choice (2AFC). Pairs of items, each shown side by
// side; the participant picks one of each pair. Its study.json keys: criterion, either items
// (every pair of them once) or pairs (explicit [a, b] pairs), shuffle (per participant: the
// order of the pairs and which item of a pair is on the left; default true), practice.
// Stored answer: [{"left": id, "right": id, "chosen": id}, ...] in the order shown.
// Its analysis (results.json "forced_choice", docs/analysis.md): per task, per pair how often
// each item was chosen with the exact binomial test against chance, the share of left choices
// (a side bias) with the same test, and a Thurstone Case V scale from the pair counts; and the
// report's section of those.
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "kind_support.hpp"
#include "percept/analysis/binomial.hpp"
#include "percept/analysis/case_v.hpp"
#include "percept/analysis/kind_analysis.hpp"
#include "percept/formats/responses.hpp"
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
  return to_json(spec_of<ForcedChoiceSpec>(task).pairs);
}

// One pair as the page showed it and the item chosen.
struct Choice {
  std::string left, right, chosen;
};

// A trial's exported `choices` (export_json below writes them): errors name the file, line and
// JSON path, as the responses reader's do.
std::vector<Choice> read_choices(const analysis::Trial& t) {
  const auto fail = [&t](const std::string& path, std::string_view message) {
    formats::responses::fail(t.source, t.path + ".choices" + path, message);
  };
  const auto it = t.fields.find("choices");
  if (it == t.fields.end()) fail("", "missing");
  if (!it->is_array()) fail("", "expected a list of {\"left\", \"right\", \"chosen\"}");
  std::vector<Choice> out;
  for (std::size_t i = 0; i < it->size(); ++i) {
    const std::string at = std::string("[").append(std::to_string(i)).append("]");
    const nlohmann::json& c = (*it)[i];
    if (!c.is_object()) fail(at, "expected {\"left\", \"right\", \"chosen\"}");
    const auto item = [&](const char* key) {
      const auto v = c.find(key);
      if (v == c.end()) fail(at + "." + key, "missing");
      if (!v->is_string()) fail(at + "." + key, "expected a string, got " + v->dump());
      return v->get<std::string>();
    };
    Choice choice{item("left"), item("right"), item("chosen")};
    if (choice.chosen != choice.left && choice.chosen != choice.right)
      fail(at + ".chosen", "must be its left or right item");
    out.push_back(std::move(choice));
  }
  return out;
}

// {"tasks": [{"task", "criterion", "judges", "items", "labels", "pairs": [{"a", "b", "n",
// "a_chosen", "b_chosen", "p"}], "left": {"n", "chosen", "p"}, "case_v": {"items", "scale_z",
// "scale_jod"}}]} over the participants' forced-choice trials, tasks in order of first
// appearance, items in order of first appearance, pairs keyed a < b; null when there are none.
nlohmann::json summarise(const analysis::KindAnalysisInput& in) {
  struct Tally {
    std::string criterion;
    std::vector<std::string> items;  // in order of first appearance
    std::map<std::pair<std::string, std::string>, std::array<std::int64_t, 2>> pairs;  // a < b
    std::int64_t left = 0, total = 0, judges = 0;
  };
  std::vector<std::string> order;
  std::map<std::string, Tally> tasks;
  for (const auto* p : in.participants)
    for (const auto& t : p->trials) {
      if (t.type != "forced_choice") continue;
      const std::vector<Choice> choices = read_choices(t);
      if (choices.empty()) continue;
      auto [it, fresh] = tasks.try_emplace(t.task);
      if (fresh) order.push_back(t.task);
      Tally& tally = it->second;
      tally.criterion = t.criterion;
      ++tally.judges;
      for (const auto& c : choices) {
        for (const auto* id : {&c.left, &c.right})
          if (std::find(tally.items.begin(), tally.items.end(), *id) == tally.items.end())
            tally.items.push_back(*id);
        const bool swapped = c.right < c.left;
        auto& counts =
            tally.pairs[swapped ? std::pair(c.right, c.left) : std::pair(c.left, c.right)];
        ++counts[(c.chosen == c.left) == swapped ? 1 : 0];  // [a chosen, b chosen]
        tally.left += c.chosen == c.left;
        ++tally.total;
      }
    }
  if (order.empty()) return nullptr;
  using analysis::binomial_two_sided_p;
  nlohmann::json out = nlohmann::json::array();
  for (const auto& id : order) {
    const Tally& tally = tasks[id];
    nlohmann::json pairs = nlohmann::json::array(), labels = nlohmann::json::array();
    for (const auto& item : tally.items) labels.push_back(in.label(item));
    analysis::PairCounts counts;
    counts.items = tally.items;
    counts.wins.assign(tally.items.size(), std::vector<double>(tally.items.size(), 0));
    const auto index = [&](const std::string& item) {
      return static_cast<std::size_t>(std::find(tally.items.begin(), tally.items.end(), item) -
                                      tally.items.begin());
    };
    for (const auto& [pair, n] : tally.pairs) {
      pairs.push_back({{"a", pair.first},
                       {"b", pair.second},
                       {"n", n[0] + n[1]},
                       {"a_chosen", n[0]},
                       {"b_chosen", n[1]},
                       {"p", binomial_two_sided_p(n[0], n[0] + n[1])}});
      counts.wins[index(pair.first)][index(pair.second)] += static_cast<double>(n[0]);
      counts.wins[index(pair.second)][index(pair.first)] += static_cast<double>(n[1]);
    }
    nlohmann::json t = {{"task", id},
                        {"criterion", tally.criterion},
                        {"judges", tally.judges},
                        {"items", tally.items},
                        {"labels", labels},
                        {"pairs", pairs},
                        {"left",
                         {{"n", tally.total},
                          {"chosen", tally.left},
                          {"p", binomial_two_sided_p(tally.left, tally.total)}}}};
    if (tally.items.size() >= 2) {
      const analysis::CaseV scale = analysis::thurstone_case_v(counts);
      t["case_v"] = {
          {"items", scale.items}, {"scale_z", scale.scale_z}, {"scale_jod", scale.scale_jod}};
    }
    out.push_back(std::move(t));
  }
  return {{"tasks", out}};
}

std::string label_in(const nlohmann::json& task, const nlohmann::json& id) {
  const auto& items = task["items"];
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i] == id) return task["labels"][i].get<std::string>();
  return id.get<std::string>();
}

std::string words(std::string id) {  // "coherent_motion" → "coherent motion"
  std::replace(id.begin(), id.end(), '_', ' ');
  return id;
}

// A p-value, bold below α.
std::string p_cell(const nlohmann::json& p, double alpha) {
  const bool significant = p.is_number() && p.get<double>() < alpha;
  return std::string("<td>") + (significant ? "<b>" : "") + analysis::html_number(p) +
         (significant ? "</b>" : "") + "</td>";
}

// The report's section: per task the pairs, the side bias and the Case V scale, drawn as bars
// from 0 so that the order and the distances read at a glance.
std::string report_section(const nlohmann::json& block, const formats::results::Document& results) {
  using analysis::html_escape;
  using analysis::html_number;
  using analysis::html_scale_number;
  using analysis::on_scale;
  const double alpha = results.options.alpha;
  std::ostringstream h;
  for (const auto& t : block["tasks"]) {
    const std::string criterion = t["criterion"].get<std::string>();
    h << "<h2>Forced choice" << (criterion.empty() ? "" : ": " + html_escape(words(criterion)))
      << " <small>(task " << html_escape(t["task"].get<std::string>())
      << ")</small></h2><p class=\"note\">" << t["judges"]
      << (t["judges"] == 1 ? " judge, " : " judges, ") << t["pairs"].size()
      << (t["pairs"].size() == 1 ? " pair, " : " pairs, ") << t["left"]["n"]
      << " choices. Per pair how often each item was chosen, with the exact two-sided binomial "
         "test against chance (½, as scipy.stats.binomtest; not corrected for the number of "
         "pairs); <b>bold</b>: p &lt; α = "
      << html_number(alpha) << ".</p>";
    h << "<table><tr><th>item a</th><th style=\"text-align:left\">item "
         "b</th><th>judgements</th><th>a chosen</th>"
         "<th>b chosen</th><th>share of a</th><th>p</th></tr>";
    for (const auto& p : t["pairs"]) {
      const double n = p["n"].get<double>();
      h << "<tr><td>" << html_escape(label_in(t, p["a"])) << "</td><td style=\"text-align:left\">"
        << html_escape(label_in(t, p["b"])) << "</td><td>" << p["n"] << "</td><td>" << p["a_chosen"]
        << "</td><td>" << p["b_chosen"] << "</td><td>"
        << (n > 0 ? html_number(100 * p["a_chosen"].get<double>() / n, 3) + " %" : "–") << "</td>"
        << p_cell(p["p"], alpha) << "</tr>";
    }
    h << "</table>";
    const auto& left = t["left"];
    const double n = left["n"].get<double>();
    h << "<h3>Side bias</h3><table><tr><th>choices</th><th>left chosen</th><th>share</th>"
         "<th>p</th></tr><tr><td>"
      << left["n"] << "</td><td>" << left["chosen"] << "</td><td>"
      << (n > 0 ? html_number(100 * left["chosen"].get<double>() / n, 3) + " %" : "–") << "</td>"
      << p_cell(left["p"], alpha)
      << "</tr></table><p class=\"note\">How often the item on the left was chosen, whatever it "
         "was; the same test against ½ (H0: no side bias).</p>";
    if (!t.contains("case_v")) continue;
    const auto& cv = t["case_v"];
    std::vector<std::size_t> rows(cv["items"].size());
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = i;
    const auto jod = [&](std::size_t i) {
      return cv["scale_jod"][i].is_number() ? cv["scale_jod"][i].get<double>() : 0.0;
    };
    std::stable_sort(rows.begin(), rows.end(), [&](auto a, auto b) { return jod(a) > jod(b); });
    double extent = 1e-9, z_extent = 1e-9;
    for (const auto i : rows) {
      extent = std::max(extent, std::abs(jod(i)));
      if (cv["scale_z"][i].is_number())
        z_extent = std::max(z_extent, std::abs(cv["scale_z"][i].get<double>()));
    }
    h << "<h3>Thurstone Case V scale from the pair counts</h3><table><tr><th>item</th>"
         "<th>JOD</th><th>z</th><th style=\"text-align:center\">scale (0 in the middle)</th>"
         "</tr>";
    for (const auto i : rows) {
      const double shown = on_scale(jod(i), extent);
      const double width = 120 * std::abs(shown) / extent;  // px of one half of the bar
      const double from = shown >= 0 ? 120 : 120 - width;
      h << "<tr><td>" << html_escape(label_in(t, cv["items"][i])) << "</td><td>"
        << html_scale_number(cv["scale_jod"][i], extent) << "</td><td>"
        << html_scale_number(cv["scale_z"][i], z_extent)
        << "</td><td><div style=\"position:relative;width:240px;height:12px;"
           "background:linear-gradient(#999,#999) 120px 0/1px 100% no-repeat\">"
           "<div style=\"position:absolute;top:1px;height:10px;left:"
        << html_number(from, 5) << "px;width:" << html_number(width, 5)
        << "px;background:#0072B2\"></div></div></td></tr>";
    }
    h << "</table><p class=\"note\">Maximum likelihood with the probit link on the pair counts "
         "(each pair also counts 0.5 virtual comparisons judged as a tie, so that a unanimous "
         "pair stays finite), mean 0; higher = chosen more often. 1 JOD = 75 % of choices; no "
         "intervals.</p>";
  }
  return h.str();
}

// One line per task for `percept analyze`: judges, pairs, choices and the side bias.
std::string text_summary(const nlohmann::json& block) {
  const auto count = [](const nlohmann::json& n, const char* word) {
    return n.dump() + " " + word + (n == 1 ? ", " : "s, ");
  };
  std::ostringstream out;
  for (const auto& t : block["tasks"])
    out << "task " << t["task"].get<std::string>()
        << " (forced choice): " << count(t["judges"], "judge") << count(t["pairs"].size(), "pair")
        << count(t["left"]["n"], "choice") << t["left"]["chosen"]
        << " of them the left item (side bias p = " << analysis::html_number(t["left"]["p"])
        << ")\n";
  return out.str();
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
    std::vector<Pair> pairs = spec_of<ForcedChoiceSpec>(task).pairs;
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

  const analysis::KindAnalysis* analysis() const override {
    static const analysis::KindAnalysis hook{"forced_choice", summarise, report_section,
                                             text_summary};
    return &hook;
  }
};

}  // namespace

const TaskKind& forced_choice_kind() {
  static const ForcedChoiceKind kind;
  return kind;
}

}  // namespace percept::server::kinds
