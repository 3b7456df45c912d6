#include "percept/analysis/study.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include "percept/analysis/case_v.hpp"
#include "percept/analysis/correlation.hpp"
#include "percept/analysis/input.hpp"
#include "percept/analysis/kind_analysis.hpp"
#include "percept/analysis/normality.hpp"
#include "percept/analysis/plackett_luce.hpp"
#include "percept/analysis/plan.hpp"
#include "percept/analysis/ranking.hpp"
#include "percept/core/errors.hpp"
#include "percept/formats/csv.hpp"
#include "percept/formats/method_labels.hpp"

namespace percept::analysis {
namespace {

using nlohmann::json;
namespace res = formats::results;

res::FiveNumbers five_of(const FiveNumber& f) { return {f.min, f.q1, f.median, f.q3, f.max}; }

// Kendall's W of a subset of judges, or the reason it is undefined.
res::Concordance w_of(const RankingMatrix& m) {
  res::Concordance out;
  out.m = m.judges();
  try {
    const KendallW w = kendall_w(m, true), u = kendall_w(m, false);
    out.m = w.m;
    out.W = w.W;
    out.W_uncorrected = u.W;
    out.chi2 = w.chi2;
    out.df = w.df;
    out.p = w.p;
    out.log10_p = w.log10_p;
    out.n = w.n;
  } catch (const RuntimeError& e) {
    out.error = e.what();
  }
  return out;
}

struct TaskData {
  std::string task;
  std::vector<std::string> items;  // sorted ids
  std::vector<std::vector<std::vector<std::string>>> rankings;
  std::vector<int> positions;
  std::vector<std::string> participants;
  std::vector<double> durations_s;  // NaN when absent
};

std::vector<res::PairTest> pairs_of(const std::vector<PairComparison>& pairs,
                                    const std::vector<std::string>& ids) {
  std::vector<res::PairTest> out;
  for (const auto& c : pairs)
    out.push_back(
        {ids[c.a], ids[c.b], c.statistic, c.p, c.log10_p, c.p_adjusted, c.significant, c.method});
  return out;
}

res::Task analyze_task(const TaskData& t, const std::map<std::string, ManifestItem>& manifest,
                       const MetricTable& metrics, const std::vector<Participant>& participants,
                       const StudyOptions& o) {
  const std::size_t n = t.items.size();
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < n; ++i) index[t.items[i]] = i;
  res::Task out;
  if (const auto w = o.task_words.find(t.task); w != o.task_words.end()) out.words = w->second;
  RankingMatrix m(t.items);
  for (std::size_t k = 0; k < t.rankings.size(); ++k) {
    std::vector<std::vector<std::size_t>> groups;
    for (const auto& g : t.rankings[k]) {
      groups.emplace_back();
      for (const auto& id : g) {
        const auto it = index.find(id);
        if (it == index.end())
          throw RuntimeError("participant " + t.participants[k] + ", task " + t.task +
                             ": unknown item '" + id + "'");
        groups.back().push_back(it->second);
      }
    }
    try {
      m.add_groups(groups);
    } catch (const RuntimeError& e) {
      throw RuntimeError("participant " + t.participants[k] + ", task " + t.task + ": " + e.what());
    }
  }
  out.task = t.task;
  out.items = t.items;
  std::set<std::string> scenes;
  for (const auto& id : t.items) {
    const auto it = manifest.find(id);
    out.labels.push_back(it != manifest.end() ? display_label(it->second) : id);
    out.groups.push_back(it != manifest.end() ? it->second.group : "");
    out.external.push_back(it != manifest.end() && it->second.external);
    scenes.insert(it != manifest.end() ? it->second.scene : "");
  }
  // The scene (motion) every item of the task shows, for the summary figure; else empty.
  out.scene = scenes.size() == 1 ? *scenes.begin() : std::string();
  out.judges = m.judges();

  // Concordance, merged and per presentation order (Table 10.1).
  out.kendall_w = w_of(m);
  std::set<int> positions(t.positions.begin(), t.positions.end());
  for (int pos : positions) {
    std::vector<std::size_t> sel;
    for (std::size_t k = 0; k < t.positions.size(); ++k)
      if (t.positions[k] == pos) sel.push_back(k);
    out.kendall_w_by_position[std::to_string(pos)] = w_of(m.select_judges(sel));
  }
  if (n < 2) return out;
  res::Scale& scale = out.scale.emplace();

  for (const auto& s : summarize_items(m))
    scale.item_summary.push_back({s.item, s.mean_rank, five_of(s.ranks), s.frequency});

  const auto thesis = thurstone_thesis(m);
  scale.thesis = {thesis.mean_rank, thesis.p, thesis.z};
  CaseVOptions cv;
  cv.bootstrap = o.bootstrap;
  cv.seed = o.seed;
  const auto c = thurstone_case_v(m, cv);
  scale.case_v = {c.scale_jod, c.ci_low_jod, c.ci_high_jod, c.scale_z, c.ci_low_z,
                  c.ci_high_z, "JOD",        c.bootstrap,   c.seed,    cv.prior_weight};

  // Plackett–Luce with ties beside Thurstone (its default prior keeps unanimous data finite).
  try {
    PartialRankings pr;
    pr.items = m.items();
    for (std::size_t j = 0; j < m.judges(); ++j) {
      const auto row = m.row(j);
      std::vector<std::size_t> order(n);
      for (std::size_t i = 0; i < n; ++i) order[i] = i;
      std::stable_sort(order.begin(), order.end(),
                       [&](std::size_t a, std::size_t b) { return row[a] < row[b]; });
      TiedRanking r;
      for (std::size_t k = 0; k < n; ++k) {
        if (k == 0 || row[order[k]] != row[order[k - 1]]) r.emplace_back();
        r.back().push_back(order[k]);
      }
      pr.rankings.push_back(std::move(r));
    }
    const auto pl = plackett_luce(pr);
    auto& fit = scale.plackett_luce;
    fit.log_worth = pl.log_worth;
    fit.tie = pl.tie;
    fit.tie_orders = pl.tie_orders;
    fit.loglik = pl.loglik;
    fit.iterations = pl.iterations;
    fit.qse = pl.qse;
    fit.npseudo = PlackettLuceOptions{}.npseudo;
    if (!pl.warning.empty()) fit.warning = pl.warning;
  } catch (const RuntimeError& e) {
    scale.plackett_luce = {};
    scale.plackett_luce.error = e.what();
  }

  // Normality of the proportions (Fig. 10.5 and its Shapiro–Wilk test).
  if (n >= 3) {
    auto& sw = scale.shapiro_proportions.emplace();
    try {
      const auto r = shapiro_wilk(thesis.p);
      sw.W = r.W;
      sw.p = r.p;
    } catch (const RuntimeError& e) {
      sw.error = e.what();
    }
  }
  const auto qq = normal_qq(thesis.p);
  scale.qq = {qq.theoretical, qq.sample, qq.line_slope, qq.line_intercept};

  // All pairs with both tests; the chosen one draws the groups along the thesis scale.
  PairwiseOptions po;
  po.holm = o.holm;
  po.alpha = o.alpha;
  po.test = PairTest::rank_sum;
  const auto rank_sum = all_pairs(m, po);
  po.test = PairTest::signed_rank;
  const auto signed_rank = all_pairs(m, po);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](auto a, auto b) { return thesis.mean_rank[a] < thesis.mean_rank[b]; });
  const auto& chosen = o.pair_test == PairTest::rank_sum ? rank_sum : signed_rank;
  for (auto i : order) scale.scale_order.push_back(t.items[i]);
  for (const auto& g : similarity_groups(order, chosen, n)) {
    auto& ids = scale.similarity_groups.emplace_back();
    for (auto i : g) ids.push_back(t.items[i]);
  }
  scale.pairwise = {o.pair_test == PairTest::rank_sum ? "rank-sum" : "signed-rank", o.holm, o.alpha,
                    pairs_of(rank_sum, t.items), pairs_of(signed_rank, t.items)};

  // Post-hoc power: the share of simulated studies like this one (its own Case V fit as the
  // truth, its tie pattern, its number of judges, the test and correction that drew its groups)
  // that separate each adjacent pair of the fit. Optimistic: the fit's differences are taken as
  // true; it says how sure the groups could be, not whether an effect exists.
  if (o.power_simulations > 0 && m.judges() >= 2) {
    auto& power = scale.post_hoc_power.emplace();
    try {
      const PlanDesign design = design_from_pilot(m);
      PlanOptions po2;
      po2.judges = {m.judges()};
      po2.simulations = o.power_simulations;
      po2.seed = o.seed;
      po2.test = o.pair_test;
      po2.holm = o.holm;
      po2.alpha = o.alpha;
      const Plan plan = plan_study(design, po2);
      power.kind = "post hoc, from this study's own fit";
      power.simulations = o.power_simulations;
      power.judges = m.judges();
      for (std::size_t k = 0; k + 1 < plan.order.size(); ++k)
        power.pairs.push_back({t.items[plan.order[k]], t.items[plan.order[k + 1]]});
      const auto& row = plan.rows.front();
      for (std::size_t k = 0; k < row.separated.size(); ++k)
        power.separated.push_back(row.separated[k] -
                                  (std::isfinite(row.reversed[k]) ? row.reversed[k] : 0.0));
      power.all_adjacent = row.all_adjacent;
      power.mean_W = row.mean_W;
    } catch (const RuntimeError& e) {
      power = {};
      power.error = e.what();
    }
  }

  // Durations per presentation order and the order effect (Fig. 10.3).
  auto& dur = scale.durations;
  std::map<int, std::vector<double>> by_pos;
  for (std::size_t k = 0; k < t.durations_s.size(); ++k)
    if (std::isfinite(t.durations_s[k])) by_pos[t.positions[k]].push_back(t.durations_s[k]);
  for (const auto& [pos, v] : by_pos) {
    const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
    dur.by_position[std::to_string(pos)] = {v.size(), mean, five_of(five_number(v)), v};
  }
  if (by_pos.size() >= 2) {
    const auto first = by_pos.begin(), second = std::next(first);
    const auto r = mann_whitney_u(first->second, second->second);
    dur.order_test = {{first->first, second->first}, r.statistic, r.p, r.method, "mann-whitney"};
  }

  // Criteria (Fig. 10.6): per item the share of answers that checked each criterion.
  std::set<std::string> names;
  std::map<std::string, std::map<std::string, double>> checked;
  std::map<std::string, double> answers;
  for (const auto& p : participants)
    for (const auto& [item, crit] : p.criteria) {
      if (!index.count(item)) continue;
      answers[item] += 1;
      for (const auto& [name, used] : crit) {
        names.insert(name);
        if (used) checked[item][name] += 1;
      }
    }
  if (!names.empty()) {
    auto& crit = scale.criteria.emplace();
    crit.names.assign(names.begin(), names.end());
    double total_answers = 0;
    std::map<std::string, double> total_checked;
    for (const auto& id : t.items) {
      auto& row = crit.per_item[id];
      for (const auto& name : names) {
        const double a = answers.count(id) ? answers[id] : 0;
        const double k = checked[id].count(name) ? checked[id][name] : 0;
        row[name] = a > 0 ? std::optional(k / a) : std::nullopt;  // nobody gave criteria for it
        total_checked[name] += k;
      }
      total_answers += answers.count(id) ? answers[id] : 0;
    }
    for (const auto& name : names)
      crit.overall[name] = total_answers > 0 ? total_checked[name] / total_answers : 0.0;
    crit.answers = total_answers;
  }

  // Correlation of each metric with the z-scores (Table 10.3, Fig. 10.8).
  for (std::size_t k = 0; k < metrics.names.size(); ++k) {
    std::vector<double> x, y;
    std::vector<std::string> ids, non_finite;
    for (std::size_t i = 0; i < n; ++i) {
      const auto it = metrics.values.find(t.items[i]);
      if (it == metrics.values.end()) continue;
      if (!std::isfinite(it->second[k])) {
        if (!std::isnan(it->second[k])) non_finite.push_back(t.items[i]);
        continue;
      }
      x.push_back(it->second[k]);
      y.push_back(thesis.z[i]);
      ids.push_back(t.items[i]);
    }
    if (x.size() < 3) continue;
    const auto r = pearson(x, y);
    // The thesis draws Fig. 10.8 as the regression of the metric on z (z on the x axis).
    const auto inv = pearson(y, x);
    auto& cj = scale.correlations.emplace_back(res::Correlation{metrics.names[k],
                                                                x.size(),
                                                                r.r,
                                                                r.p,
                                                                r.slope,
                                                                r.intercept,
                                                                r.r2,
                                                                ids,
                                                                x,
                                                                y,
                                                                {inv.slope, inv.intercept},
                                                                std::nullopt});
    std::string warning = r.warning;
    if (!non_finite.empty())
      warning += (warning.empty() ? "" : "; ") + std::to_string(non_finite.size()) +
                 " item(s) with an infinite value left out (e.g. '" + non_finite.front() + "')";
    if (!warning.empty()) cj.warning = warning;
  }
  return out;
}

}  // namespace

std::string display_label(const ManifestItem& item) {
  std::string mechanical = item.group;
  for (auto& c : mechanical)
    if (c == '_') c = ' ';
  if (!mechanical.empty())
    mechanical[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(mechanical[0])));
  if (item.label != mechanical) return item.label;
  return std::string(formats::method_label(item.group).value_or(item.label));
}

namespace {

// Columns that describe an item rather than measure it (`percept metric batch` writes `group`).
bool descriptive_column(const std::string& name) {
  return name == "group" || name == "label" || name == "kind";
}

}  // namespace

MetricTable read_metrics_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw RuntimeError("cannot read '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  MetricTable t;
  std::vector<std::size_t> columns;  // the metric columns, in the header's order
  std::size_t header_cells = 0;
  for (const auto& [row, cells] : formats::csv::parse(text.str(), path, {.trim = true})) {
    if (header_cells == 0) {
      header_cells = cells.size();
      for (std::size_t c = 1; c < cells.size(); ++c)
        if (!descriptive_column(cells[c])) {
          columns.push_back(c);
          t.names.push_back(cells[c]);
        }
      if (t.names.empty()) throw RuntimeError(path + ": the header needs item and a metric");
      continue;
    }
    if (cells.size() != header_cells)
      throw RuntimeError(path + ": row " + std::to_string(row) + " has " +
                         std::to_string(cells.size()) + " cells, the header has " +
                         std::to_string(header_cells));
    std::vector<double> v(t.names.size(), std::nan(""));
    for (std::size_t k = 0; k < columns.size(); ++k) {
      const std::string& cell = cells[columns[k]];
      if (cell.empty()) continue;
      // strtod reads inf, -inf and nan as batch spells them: kept non-finite, so that the
      // correlation leaves those items out and says so.
      char* end = nullptr;
      const double x = std::strtod(cell.c_str(), &end);
      if (end != cell.c_str() + cell.size())
        throw RuntimeError(path + ": row " + std::to_string(row) + ", column " +
                           std::to_string(columns[k] + 1) + " (" + t.names[k] +
                           ") is not a number ('" + cell + "')");
      v[k] = x;
    }
    t.values[cells[0]] = v;
  }
  if (t.names.empty()) throw RuntimeError(path + " is empty");
  return t;
}

StudyDefinition read_study(const std::string& study_json) {
  std::ifstream in(study_json);
  if (!in) throw RuntimeError("cannot read '" + study_json + "'");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error&) {
    throw RuntimeError(study_json + " is not valid JSON");
  }
  if (!j.is_object() || !j.contains("tasks") || !j["tasks"].is_array())
    throw RuntimeError(study_json + ": /tasks must be an array of task objects");
  StudyDefinition def;
  for (std::size_t k = 0; k < j["tasks"].size(); ++k) {
    const auto& t = j["tasks"][k];
    const std::string where = study_json + ": /tasks/" + std::to_string(k);
    if (!t.is_object() || !t.contains("id") || !t["id"].is_string())
      throw RuntimeError(where + "/id must be a string");
    const std::string type = t.value("type", "");
    if (type.size() <= 8 || type.compare(type.size() - 8, 8, "_ranking") != 0) continue;
    const std::string id = t["id"].get<std::string>();
    def.task_order.push_back(id);
    auto& words = def.task_words[id];
    if (t.contains("criterion") && t["criterion"].is_string()) words["criterion"] = t["criterion"];
    if (!t.contains("ends")) continue;
    if (!t["ends"].is_object()) throw RuntimeError(where + "/ends must be an object");
    for (const char* end : {"first", "last"}) {
      if (!t["ends"].contains(end)) continue;
      const auto& texts = t["ends"][end];
      if (!texts.is_object() || texts.empty())
        throw RuntimeError(where + "/ends/" + end + " must be an object of texts by language");
      const auto& pick = texts.contains("en") ? texts["en"] : texts.begin().value();
      if (!pick.is_string()) throw RuntimeError(where + "/ends/" + end + " must hold strings");
      words[end] = pick.get<std::string>();
    }
  }
  return def;
}

formats::results::Document analyze_study(const std::vector<Participant>& participants,
                                         const std::map<std::string, ManifestItem>& manifest,
                                         const MetricTable& metrics, const StudyOptions& o) {
  std::vector<const Participant*> included;
  std::map<std::string, std::size_t> by_status;
  std::size_t failed_catch = 0;
  for (const auto& p : participants) {
    by_status[p.status.empty() ? "unknown" : p.status] += 1;
    failed_catch += p.exclude;
    if (o.all_participants || ((p.status == "completed" || p.status.empty()) && !p.exclude))
      included.push_back(&p);
  }
  std::map<std::string, TaskData> tasks;
  std::vector<std::string> task_order;
  for (const auto* p : included)
    for (const auto& t : p->trials) {
      if (t.ranking.empty()) continue;
      auto [it, fresh] = tasks.try_emplace(t.task);
      if (fresh) {
        it->second.task = t.task;
        task_order.push_back(t.task);
      }
      auto& d = it->second;
      d.rankings.push_back(t.ranking);
      d.positions.push_back(t.position);
      d.participants.push_back(p->id);
      d.durations_s.push_back(t.client_ms   ? *t.client_ms / 1000
                              : t.server_ms ? *t.server_ms / 1000
                                            : std::nan(""));
    }
  // The task kinds' own blocks (kind_analysis.hpp), each under its kind's name.
  std::map<std::string, json> kind_blocks;
  const KindAnalysisInput input{included, [&manifest](const std::string& id) {
                                  const auto it = manifest.find(id);
                                  return it != manifest.end() ? display_label(it->second) : id;
                                }};
  std::string readers = "ranking";
  for (const auto& hook : kind_analyses()) {
    readers += " or " + hook.kind;
    if (json block = hook.summarise(input); !block.is_null()) kind_blocks[hook.kind] = block;
  }
  if (tasks.empty() && kind_blocks.empty())
    throw RuntimeError("the responses hold no " + readers + " trial to analyse");
  std::sort(task_order.begin(), task_order.end());
  if (!o.task_order.empty()) {  // the study's order first, then the others alphabetically
    auto rank = [&](const std::string& id) {
      const auto it = std::find(o.task_order.begin(), o.task_order.end(), id);
      return static_cast<std::size_t>(it - o.task_order.begin());
    };
    std::stable_sort(task_order.begin(), task_order.end(),
                     [&](const auto& a, const auto& b) { return rank(a) < rank(b); });
  }
  std::vector<Participant> kept;
  for (const auto* p : included) kept.push_back(*p);
  res::Document out;
  std::set<std::string> study_ids;
  std::size_t simulated = 0;
  for (const auto& p : participants) {
    if (!p.study_id.empty()) study_ids.insert(p.study_id);
    simulated += p.recruitment.count("SIMULATED_OBSERVER");
  }
  out.study_ids.assign(study_ids.begin(), study_ids.end());
  out.participants = {participants.size(), included.size(), by_status, failed_catch, simulated};
  out.options = {o.alpha,
                 o.holm,
                 o.pair_test == PairTest::rank_sum ? "rank-sum" : "signed-rank",
                 o.bootstrap,
                 o.seed,
                 o.all_participants,
                 o.power_simulations,
                 o.task_order.empty() ? "alphabetical" : "study"};
  out.metrics = metrics.names;
  for (const auto& name : task_order) {
    auto& d = tasks[name];
    std::set<std::string> ids;
    for (const auto& r : d.rankings)
      for (const auto& g : r) ids.insert(g.begin(), g.end());
    d.items.assign(ids.begin(), ids.end());
    out.tasks.push_back(analyze_task(d, manifest, metrics, kept, o));
  }
  // The methods rendered outside Percept (by group, with their label), for the report.
  std::map<std::string, std::string> external;
  for (const auto& t : out.tasks)
    for (std::size_t i = 0; i < t.items.size(); ++i)
      if (t.external[i]) external.emplace(t.groups[i], t.labels[i]);
  for (const auto& [group, label] : external) out.external_methods.push_back({group, label});
  out.kind_blocks = std::move(kind_blocks);
  return out;
}

}  // namespace percept::analysis
