// The results writer: every block as `percept analyze` has always written it (the keys sort as
// nlohmann::json's objects do, so the order here is only for reading).
#include "percept/formats/results.hpp"

#include "percept/core/json_output.hpp"

namespace percept::formats::results {
namespace {

using nlohmann::json;

json to_json(const Concordance& w) {
  if (w.error) return {{"error", *w.error}, {"m", w.m}};
  return {{"W", w.W},       {"W_uncorrected", w.W_uncorrected},
          {"chi2", w.chi2}, {"df", w.df},
          {"p", w.p},       {"log10_p", w.log10_p},
          {"m", w.m},       {"n", w.n}};
}

json to_json(const FiveNumbers& f) {
  return {{"min", f.min}, {"q1", f.q1}, {"median", f.median}, {"q3", f.q3}, {"max", f.max}};
}

json to_json(const PlackettLuce& pl) {
  if (pl.error) return {{"error", *pl.error}};
  json out = {{"log_worth", pl.log_worth},   {"tie", pl.tie},
              {"tie_orders", pl.tie_orders}, {"loglik", pl.loglik},
              {"iterations", pl.iterations}, {"qse", pl.qse},
              {"npseudo", pl.npseudo}};
  if (pl.warning) out["warning"] = *pl.warning;
  return out;
}

json to_json(const std::vector<PairTest>& pairs) {
  json out = json::array();
  for (const auto& c : pairs)
    out.push_back({{"a", c.a},
                   {"b", c.b},
                   {"statistic", c.statistic},
                   {"p", c.p},
                   {"log10_p", c.log10_p},
                   {"p_adjusted", c.p_adjusted},
                   {"significant", c.significant},
                   {"method", c.method}});
  return out;
}

json to_json(const PostHocPower& p) {
  if (p.error) return {{"error", *p.error}};
  json pairs = json::array();
  for (const auto& [a, b] : p.pairs) pairs.push_back(json::array({a, b}));
  return {{"kind", p.kind},    {"simulations", p.simulations}, {"judges", p.judges},
          {"pairs", pairs},    {"separated", p.separated},     {"all_adjacent", p.all_adjacent},
          {"mean_W", p.mean_W}};
}

json to_json(const Durations& d) {
  json out = json::object();
  for (const auto& [pos, v] : d.by_position)
    out["by_position"][pos] = {
        {"n", v.n}, {"mean_s", v.mean_s}, {"seconds", to_json(v.seconds)}, {"values", v.values}};
  if (d.order_test)
    out["order_test"] = {{"positions", d.order_test->positions},
                         {"U", d.order_test->U},
                         {"p", d.order_test->p},
                         {"method", d.order_test->method},
                         {"test", d.order_test->test}};
  return out;
}

json to_json(const Criteria& c) {
  json out;
  out["names"] = c.names;
  for (const auto& [id, row] : c.per_item) {
    json shares = json::object();
    for (const auto& [name, share] : row) shares[name] = share ? json(*share) : json();
    out["per_item"][id] = shares;
  }
  for (const auto& [name, share] : c.overall) out["overall"][name] = share;
  out["answers"] = c.answers;
  return out;
}

json to_json(const Correlation& c) {
  json out = {
      {"metric", c.metric},
      {"n", c.n},
      {"r", c.r},
      {"p", c.p},
      {"slope", c.slope},
      {"intercept", c.intercept},
      {"r2", c.r2},
      {"items", c.items},
      {"x", c.x},
      {"z", c.z},
      {"metric_on_z", {{"slope", c.metric_on_z.slope}, {"intercept", c.metric_on_z.intercept}}}};
  if (c.warning) out["warning"] = *c.warning;
  return out;
}

void write_scale(const Scale& s, json& out) {
  json items = json::array();
  for (const auto& i : s.item_summary)
    items.push_back({{"id", i.id},
                     {"mean_rank", i.mean_rank},
                     {"ranks", to_json(i.ranks)},
                     {"frequency", i.frequency}});
  out["item_summary"] = items;
  out["thesis"] = {{"p", s.thesis.p}, {"z", s.thesis.z}, {"mean_rank", s.thesis.mean_rank}};
  const CaseV& c = s.case_v;
  out["case_v"] = {{"scale", c.scale},       {"ci_low", c.ci_low},
                   {"ci_high", c.ci_high},   {"scale_z", c.scale_z},
                   {"ci_low_z", c.ci_low_z}, {"ci_high_z", c.ci_high_z},
                   {"units", c.units},       {"bootstrap", c.bootstrap},
                   {"seed", c.seed},         {"prior_weight", c.prior_weight}};
  out["plackett_luce"] = to_json(s.plackett_luce);
  if (s.shapiro_proportions)
    out["shapiro_proportions"] =
        s.shapiro_proportions->error
            ? json{{"error", *s.shapiro_proportions->error}}
            : json{{"W", s.shapiro_proportions->W}, {"p", s.shapiro_proportions->p}};
  out["qq"] = {{"theoretical", s.qq.theoretical},
               {"sample", s.qq.sample},
               {"slope", s.qq.slope},
               {"intercept", s.qq.intercept}};
  out["pairwise"] = {{"groups_test", s.pairwise.groups_test},
                     {"holm", s.pairwise.holm},
                     {"alpha", s.pairwise.alpha},
                     {"rank_sum", to_json(s.pairwise.rank_sum)},
                     {"signed_rank", to_json(s.pairwise.signed_rank)}};
  out["scale_order"] = s.scale_order;
  json groups = json::array();
  for (const auto& g : s.similarity_groups) groups.push_back(g);
  out["similarity_groups"] = groups;
  if (s.post_hoc_power) out["post_hoc_power"] = to_json(*s.post_hoc_power);
  out["durations"] = to_json(s.durations);
  if (s.criteria) out["criteria"] = to_json(*s.criteria);
  json cors = json::array();
  for (const auto& c : s.correlations) cors.push_back(to_json(c));
  out["correlations"] = cors;
}

json to_json(const Task& t) {
  json out;
  out["task"] = t.task;
  out["items"] = t.items;
  out["labels"] = t.labels;
  out["scene"] = t.scene;
  out["words"] = json::object();
  for (const auto& [k, v] : t.words) out["words"][k] = v;
  out["groups"] = t.groups;
  out["external"] = t.external;
  out["judges"] = t.judges;
  out["kendall_w"]["merged"] = to_json(t.kendall_w);
  for (const auto& [pos, w] : t.kendall_w_by_position)
    out["kendall_w"]["by_position"][pos] = to_json(w);
  if (t.scale) write_scale(*t.scale, out);
  return out;
}

}  // namespace

json to_json(const Document& r) {
  json out;
  out["format"] = format;
  out["study_ids"] = r.study_ids;
  const Participants& p = r.participants;
  out["participants"] = {{"total", p.total},
                         {"included", p.included},
                         {"by_status", p.by_status},
                         {"failed_catch", p.failed_catch},
                         {"simulated", p.simulated}};
  const Options& o = r.options;
  out["options"] = {{"alpha", o.alpha},
                    {"holm", o.holm},
                    {"groups_test", o.groups_test},
                    {"bootstrap", o.bootstrap},
                    {"seed", o.seed},
                    {"all_participants", o.all_participants},
                    {"power_simulations", o.power_simulations},
                    {"task_order", o.task_order}};
  out["metrics"] = r.metrics;
  out["tasks"] = json::array();
  for (const auto& t : r.tasks) out["tasks"].push_back(to_json(t));
  out["external_methods"] = json::array();
  for (const auto& m : r.external_methods)
    out["external_methods"].push_back({{"group", m.group}, {"label", m.label}});
  for (const auto& [name, block] : r.kind_blocks) out[name] = block;
  json_output::sanitize(out);
  return out;
}

}  // namespace percept::formats::results
