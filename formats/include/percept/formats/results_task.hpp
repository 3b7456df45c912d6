#pragma once
// The blocks of one ranking task in results.json (docs/formats.md "Analysis results"): what
// `percept analyze` computes per task and the report reads. Field names are the JSON keys;
// numbers keep the JSON type they are written with (std::size_t and int as integers, double as
// floating point, so 3.0 stays "3.0"); a non-finite double is written as null and read back as
// NaN.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace percept::formats::results {

// Kendall's W of a set of judges ("kendall_w"/"merged" and "by_position"/<position>).
struct Concordance {
  std::size_t m = 0;                 // judges
  std::optional<std::string> error;  // set: W is undefined and the block holds only error and m
  double W = 0, W_uncorrected = 0, chi2 = 0, df = 0, p = 1, log10_p = 0;
  std::size_t n = 0;  // items
};

struct FiveNumbers {
  double min = 0, q1 = 0, median = 0, q3 = 0, max = 0;
};

// "item_summary": one per item, in the order of "items".
struct ItemSummary {
  std::string id;
  double mean_rank = 0;
  FiveNumbers ranks;
  std::vector<double> frequency;  // how often at rank 1, 2, …
};

// "thesis": the thesis's scale (per item, in the order of "items").
struct ThesisScale {
  std::vector<double> mean_rank, p, z;
};

// "case_v": Thurstone Case V (per item; the intervals empty without bootstrap).
struct CaseV {
  std::vector<double> scale, ci_low, ci_high;  // JOD
  std::vector<double> scale_z, ci_low_z, ci_high_z;
  std::string units;
  std::size_t bootstrap = 0;
  std::uint64_t seed = 0;
  double prior_weight = 0;
};

// "plackett_luce": the fit, or only the reason it failed.
struct PlackettLuce {
  std::optional<std::string> error;  // set: the other fields are absent
  std::vector<double> log_worth, tie, qse;
  std::vector<int> tie_orders;
  double loglik = 0;
  std::size_t iterations = 0;
  double npseudo = 0;
  std::optional<std::string> warning;
};

// "shapiro_proportions": Shapiro–Wilk of the thesis proportions (tasks of three items or more).
struct ShapiroWilk {
  std::optional<std::string> error;  // set: W and p are absent
  double W = 1, p = 1;
};

// "qq": the normal Q-Q plot of the proportions.
struct QQPlot {
  std::vector<double> theoretical, sample;
  double slope = 0, intercept = 0;
};

// One row of "pairwise"/"rank_sum" or "signed_rank".
struct PairTest {
  std::string a, b;
  double statistic = 0, p = 1, log10_p = 0, p_adjusted = 1;
  bool significant = false;
  std::string method;
};

struct Pairwise {
  std::string groups_test;  // rank-sum | signed-rank: the test that drew the groups
  bool holm = false;
  double alpha = 0.05;
  std::vector<PairTest> rank_sum, signed_rank;
};

// "post_hoc_power": simulated studies of the task's own fit, or only the reason it failed.
struct PostHocPower {
  std::optional<std::string> error;  // set: the other fields are absent
  std::string kind;
  std::size_t simulations = 0, judges = 0;
  std::vector<std::array<std::string, 2>> pairs;  // adjacent pairs of the fit, first ranked first
  std::vector<double> separated;                  // per pair, the share of studies separating it
  double all_adjacent = 0, mean_W = 0;
};

// "durations"/"by_position"/<position>.
struct PositionDurations {
  std::size_t n = 0;
  double mean_s = 0;
  FiveNumbers seconds;
  std::vector<double> values;
};

// "durations"/"order_test": Mann–Whitney U between the first two positions.
struct OrderTest {
  std::array<int, 2> positions{};
  double U = 0, p = 1;
  std::string method, test;
};

struct Durations {
  // Keyed by the position as written ("1", "2", …; JSON objects sort their keys as strings).
  std::map<std::string, PositionDurations> by_position;  // empty: no durations (key absent)
  std::optional<OrderTest> order_test;
};

// "criteria": per item (by id) and overall, the share of answers that checked each criterion.
struct Criteria {
  std::vector<std::string> names;
  std::map<std::string, std::map<std::string, std::optional<double>>> per_item;  // null: no answer
  std::map<std::string, double> overall;
  double answers = 0;
};

struct Line {
  double slope = 0, intercept = 0;
};

// One of "correlations": a metric against the thesis z-scores.
struct Correlation {
  std::string metric;
  std::size_t n = 0;
  double r = 0, p = 1, slope = 0, intercept = 0, r2 = 0;
  std::vector<std::string> items;
  std::vector<double> x, z;
  Line metric_on_z;  // the regression of the metric on z (Fig. 10.8)
  std::optional<std::string> warning;
};

// The blocks of a task with at least two items (in the task's JSON object beside the others).
struct Scale {
  std::vector<ItemSummary> item_summary;
  ThesisScale thesis;
  CaseV case_v;
  PlackettLuce plackett_luce;
  std::optional<ShapiroWilk> shapiro_proportions;  // absent below three items
  QQPlot qq;
  Pairwise pairwise;
  std::vector<std::string> scale_order;                     // items by mean rank
  std::vector<std::vector<std::string>> similarity_groups;  // along scale_order
  std::optional<PostHocPower> post_hoc_power;               // absent: not asked or one judge
  Durations durations;
  std::optional<Criteria> criteria;  // absent: no criteria answered for the task's items
  std::vector<Correlation> correlations;
};

// One of "tasks".
struct Task {
  std::string task;
  std::vector<std::string> items, labels, groups;  // per item, items sorted
  std::vector<bool> external;
  std::string scene;                         // the scene every item shows, else empty
  std::map<std::string, std::string> words;  // the study's criterion and ranking ends
  std::size_t judges = 0;
  Concordance kendall_w;                                     // "kendall_w"/"merged"
  std::map<std::string, Concordance> kendall_w_by_position;  // "kendall_w"/"by_position"
  std::optional<Scale> scale;  // absent: fewer than two items (then none of its keys is written)
};

}  // namespace percept::formats::results
