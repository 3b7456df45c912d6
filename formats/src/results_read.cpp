// The results reader: every key the writer writes is required (optional blocks where the writer
// leaves them out), each with its type; errors name the JSON pointer.
#include <set>

#include "json_reader.hpp"
#include "percept/formats/results.hpp"

namespace percept::formats::results {
namespace {

using detail::JsonReader;

std::optional<std::string> optional_string(const JsonReader& r, const char* key) {
  if (const auto v = r.find(key)) return v->string();
  return std::nullopt;
}

Concordance read_concordance(const JsonReader& r) {
  Concordance w;
  w.m = r["m"].count();
  w.error = optional_string(r, "error");
  if (w.error) return w;
  w.W = r["W"].number();
  w.W_uncorrected = r["W_uncorrected"].number();
  w.chi2 = r["chi2"].number();
  w.df = r["df"].number();
  w.p = r["p"].number();
  w.log10_p = r["log10_p"].number();
  w.n = r["n"].count();
  return w;
}

FiveNumbers read_five(const JsonReader& r) {
  return {r["min"].number(), r["q1"].number(), r["median"].number(), r["q3"].number(),
          r["max"].number()};
}

CaseV read_case_v(const JsonReader& r) {
  CaseV c;
  c.scale = r["scale"].numbers();
  c.ci_low = r["ci_low"].numbers();
  c.ci_high = r["ci_high"].numbers();
  c.scale_z = r["scale_z"].numbers();
  c.ci_low_z = r["ci_low_z"].numbers();
  c.ci_high_z = r["ci_high_z"].numbers();
  c.units = r["units"].string();
  c.bootstrap = r["bootstrap"].count();
  c.seed = r["seed"].count();
  c.prior_weight = r["prior_weight"].number();
  return c;
}

PlackettLuce read_plackett_luce(const JsonReader& r) {
  PlackettLuce pl;
  pl.error = optional_string(r, "error");
  if (pl.error) return pl;
  pl.log_worth = r["log_worth"].numbers();
  pl.tie = r["tie"].numbers();
  pl.tie_orders = r["tie_orders"].array([](const JsonReader& e) { return e.integer(); });
  pl.loglik = r["loglik"].number();
  pl.iterations = r["iterations"].count();
  pl.qse = r["qse"].numbers();
  pl.npseudo = r["npseudo"].number();
  pl.warning = optional_string(r, "warning");
  return pl;
}

ShapiroWilk read_shapiro(const JsonReader& r) {
  ShapiroWilk s;
  s.error = optional_string(r, "error");
  if (s.error) return s;
  s.W = r["W"].number();
  s.p = r["p"].number();
  return s;
}

std::vector<PairTest> read_pairs(const JsonReader& r) {
  return r.array([](const JsonReader& e) {
    PairTest c;
    c.a = e["a"].string();
    c.b = e["b"].string();
    c.statistic = e["statistic"].number();
    c.p = e["p"].number();
    c.log10_p = e["log10_p"].number();
    c.p_adjusted = e["p_adjusted"].number();
    c.significant = e["significant"].boolean();
    c.method = e["method"].string();
    return c;
  });
}

Pairwise read_pairwise(const JsonReader& r) {
  Pairwise p;
  p.groups_test = r["groups_test"].string();
  p.holm = r["holm"].boolean();
  p.alpha = r["alpha"].number();
  p.rank_sum = read_pairs(r["rank_sum"]);
  p.signed_rank = read_pairs(r["signed_rank"]);
  return p;
}

PostHocPower read_power(const JsonReader& r) {
  PostHocPower p;
  p.error = optional_string(r, "error");
  if (p.error) return p;
  p.kind = r["kind"].string();
  p.simulations = r["simulations"].count();
  p.judges = r["judges"].count();
  p.pairs = r["pairs"].array([](const JsonReader& e) {
    const auto ids = e.strings();
    if (ids.size() != 2) e.fail("must hold two item ids");
    return std::array<std::string, 2>{ids[0], ids[1]};
  });
  p.separated = r["separated"].numbers();
  p.all_adjacent = r["all_adjacent"].number();
  p.mean_W = r["mean_W"].number();
  return p;
}

Durations read_durations(const JsonReader& r) {
  Durations d;
  if (const auto by = r.find("by_position"))
    by->members([&](const std::string& pos, const JsonReader& v) {
      d.by_position[pos] = {v["n"].count(), v["mean_s"].number(), read_five(v["seconds"]),
                            v["values"].numbers()};
    });
  if (const auto t = r.find("order_test")) {
    OrderTest o;
    const auto positions = (*t)["positions"].array([](const JsonReader& e) { return e.integer(); });
    if (positions.size() != 2) (*t)["positions"].fail("must hold two positions");
    o.positions = {positions[0], positions[1]};
    o.U = (*t)["U"].number();
    o.p = (*t)["p"].number();
    o.method = (*t)["method"].string();
    o.test = (*t)["test"].string();
    d.order_test = o;
  }
  return d;
}

Criteria read_criteria(const JsonReader& r) {
  Criteria c;
  c.names = r["names"].strings();
  r["per_item"].members([&](const std::string& id, const JsonReader& row) {
    row.members([&](const std::string& name, const JsonReader& share) {
      c.per_item[id][name] =
          share.value().is_null() ? std::nullopt : std::optional<double>(share.number());
    });
  });
  r["overall"].members(
      [&](const std::string& name, const JsonReader& share) { c.overall[name] = share.number(); });
  c.answers = r["answers"].number();
  return c;
}

Correlation read_correlation(const JsonReader& r) {
  Correlation c;
  c.metric = r["metric"].string();
  c.n = r["n"].count();
  c.r = r["r"].number();
  c.p = r["p"].number();
  c.slope = r["slope"].number();
  c.intercept = r["intercept"].number();
  c.r2 = r["r2"].number();
  c.items = r["items"].strings();
  c.x = r["x"].numbers();
  c.z = r["z"].numbers();
  c.metric_on_z = {r["metric_on_z"]["slope"].number(), r["metric_on_z"]["intercept"].number()};
  c.warning = optional_string(r, "warning");
  return c;
}

// An array that the report indexes alongside another: `size` entries (`what` says which).
void expect_size(const JsonReader& r, std::size_t size, const std::string& what) {
  if (r.value().size() != size)
    r.fail("must hold one entry per " + what + " (" + std::to_string(size) + ")");
}

// The per-item arrays of a task's scale hold one entry per item (the intervals none without
// bootstrap), a correlation's arrays one per value, a criteria table every item and criterion,
// and the ids it lists are the task's items: the report indexes and looks them up so, and a
// document from another writer must not make it read past an end.
void check_sizes(const JsonReader& r, const Task& t) {
  const std::size_t n = t.items.size();
  const Scale& s = *t.scale;
  expect_size(r["item_summary"], n, "item");
  for (const char* key : {"mean_rank", "p", "z"}) expect_size(r["thesis"][key], n, "item");
  for (const char* key : {"scale", "scale_z"}) expect_size(r["case_v"][key], n, "item");
  const std::size_t ci = s.case_v.ci_low.empty() ? 0 : n;
  for (const char* key : {"ci_low", "ci_high", "ci_low_z", "ci_high_z"})
    expect_size(r["case_v"][key], ci, ci ? "item" : "item or none");
  if (!s.plackett_luce.error)
    for (const char* key : {"log_worth", "qse"}) expect_size(r["plackett_luce"][key], n, "item");
  for (const char* key : {"theoretical", "sample"}) expect_size(r["qq"][key], n, "item");
  if (s.post_hoc_power && !s.post_hoc_power->error)
    expect_size(r["post_hoc_power"]["separated"], s.post_hoc_power->pairs.size(), "pair");
  for (std::size_t k = 0; k < s.correlations.size(); ++k) {
    const JsonReader c = r["correlations"].at(k);
    for (const char* key : {"items", "z"}) expect_size(c[key], s.correlations[k].x.size(), "x");
  }
  // Item ids the report looks up among the task's items.
  const std::set<std::string> ids(t.items.begin(), t.items.end());
  const auto known = [&](const JsonReader& list) {
    list.array([&](const JsonReader& e) {
      if (!ids.count(e.string())) e.fail("is not one of the task's items ('" + e.string() + "')");
      return 0;
    });
  };
  known(r["scale_order"]);
  for (std::size_t g = 0; g < s.similarity_groups.size(); ++g) known(r["similarity_groups"].at(g));
  if (s.post_hoc_power && !s.post_hoc_power->error)
    for (std::size_t k = 0; k < s.post_hoc_power->pairs.size(); ++k)
      known(r["post_hoc_power"]["pairs"].at(k));
  for (std::size_t k = 0; k < s.correlations.size(); ++k) known(r["correlations"].at(k)["items"]);
  if (s.criteria)  // operator[] fails naming the path of a missing item or criterion
    for (const auto& name : s.criteria->names) {
      for (const auto& id : t.items) (void)r["criteria"]["per_item"][id.c_str()][name.c_str()];
      (void)r["criteria"]["overall"][name.c_str()];
    }
}

Scale read_scale(const JsonReader& r) {
  Scale s;
  s.item_summary = r["item_summary"].array([](const JsonReader& e) {
    return ItemSummary{e["id"].string(), e["mean_rank"].number(), read_five(e["ranks"]),
                       e["frequency"].numbers()};
  });
  const auto thesis = r["thesis"];
  s.thesis = {thesis["mean_rank"].numbers(), thesis["p"].numbers(), thesis["z"].numbers()};
  s.case_v = read_case_v(r["case_v"]);
  s.plackett_luce = read_plackett_luce(r["plackett_luce"]);
  if (const auto sw = r.find("shapiro_proportions")) s.shapiro_proportions = read_shapiro(*sw);
  const auto qq = r["qq"];
  s.qq = {qq["theoretical"].numbers(), qq["sample"].numbers(), qq["slope"].number(),
          qq["intercept"].number()};
  s.pairwise = read_pairwise(r["pairwise"]);
  s.scale_order = r["scale_order"].strings();
  s.similarity_groups =
      r["similarity_groups"].array([](const JsonReader& e) { return e.strings(); });
  if (const auto p = r.find("post_hoc_power")) s.post_hoc_power = read_power(*p);
  s.durations = read_durations(r["durations"]);
  if (const auto c = r.find("criteria")) s.criteria = read_criteria(*c);
  s.correlations = r["correlations"].array(read_correlation);
  return s;
}

Task read_task(const JsonReader& r) {
  Task t;
  t.task = r["task"].string();
  t.items = r["items"].strings();
  t.labels = r["labels"].strings();
  t.groups = r["groups"].strings();
  t.external = r["external"].array([](const JsonReader& e) { return e.boolean(); });
  for (const auto* per_item : {"labels", "groups", "external"})
    if (r[per_item].value().size() != t.items.size())
      r[per_item].fail("must hold one entry per item (" + std::to_string(t.items.size()) + ")");
  t.scene = r["scene"].string();
  r["words"].members(
      [&](const std::string& key, const JsonReader& v) { t.words[key] = v.string(); });
  t.judges = r["judges"].count();
  const auto w = r["kendall_w"];
  t.kendall_w = read_concordance(w["merged"]);
  if (const auto by = w.find("by_position"))
    by->members([&](const std::string& pos, const JsonReader& v) {
      t.kendall_w_by_position[pos] = read_concordance(v);
    });
  // The writer writes the scale's blocks together, for tasks of two items or more.
  if (r.has("thesis")) {
    t.scale = read_scale(r);
    check_sizes(r, t);
  }
  return t;
}

const std::set<std::string> document_keys{"format",  "study_ids", "participants",     "options",
                                          "metrics", "tasks",     "external_methods", "warnings"};

}  // namespace

Document from_json(const nlohmann::json& json, std::string_view source) {
  const JsonReader r(json, source);
  r.object();
  if (r["format"].string() != format)
    r["format"].fail("must be \"" + std::string(format) + "\", not \"" + r["format"].string() +
                     "\"");
  Document d;
  d.study_ids = r["study_ids"].strings();
  const auto p = r["participants"];
  d.participants.total = p["total"].count();
  d.participants.included = p["included"].count();
  p["by_status"].members([&](const std::string& status, const JsonReader& n) {
    d.participants.by_status[status] = n.count();
  });
  d.participants.failed_catch = p["failed_catch"].count();
  d.participants.simulated = p["simulated"].count();
  const auto o = r["options"];
  d.options = {o["alpha"].number(),
               o["holm"].boolean(),
               o["groups_test"].string(),
               o["bootstrap"].count(),
               o["seed"].count(),
               o["all_participants"].boolean(),
               o["power_simulations"].count(),
               o["task_order"].string()};
  d.metrics = r["metrics"].strings();
  d.tasks = r["tasks"].array(read_task);
  d.external_methods = r["external_methods"].array([](const JsonReader& e) {
    return ExternalMethod{e["group"].string(), e["label"].string()};
  });
  r.members([&](const std::string& key, const JsonReader& block) {
    if (document_keys.count(key)) return;
    block.object();
    d.kind_blocks[key] = block.value();
  });
  return d;
}

}  // namespace percept::formats::results
