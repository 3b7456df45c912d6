// Calibration of the whole study pipeline with simulated Thurstonian observers (validation
// only): `percept serve` (real HTTP, SQLite) → `percept export` → analysis, on
//   - null panels (every μ equal): rejection rate of the paired signed-rank test and of the
//     thesis's rank-sum test at α = 0.05, uncorrected and Holm-corrected, with the share of
//     panel-tasks whose similarity groups would split, and the mean W against 1/m;
//   - scale panels (the latent scale of the test): mean W against its expectation and the
//     recovery of μ by the thesis z and Case V (Pearson r), against the number of observers.
//   null_calibration [--panels 1000] [--observers 50] [--scale-panels 100] [--threads 8]
//                    [--seed 1] [--work DIR]   (DIR on tmpfs keeps fsync out of the timing)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numeric>
#include <random>
#include <string>

#include <nlohmann/json.hpp>

#include "calibration.hpp"
#include "observer.hpp"
#include "percept/analysis/correlation.hpp"
#include "percept/analysis/study.hpp"
#include "served_study.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
using namespace percept::sim;

namespace {

const std::vector<double> mu_s1 = {-1.4, -0.9, -0.8, -0.3, 0.0, 0.1, 0.5, 0.6, 1.0, 1.5};
const std::vector<double> mu_s2 = {0.9, -1.2, 0.3, -0.4, 1.3, -0.1, 0.6, -0.7, 0.0, 1.6};
const std::vector<double> mu_r = {-1.0, -0.5, 0.0, 0.2, 0.6, 1.1};
const char* methods[] = {"shower_door", "texture_mapping", "dynamic_2d",
                         "advection",   "solid_texture",   "npr_gabor"};
constexpr double tie = 0.2;

std::map<std::string, ObserverModel> scale_models() {
  std::map<std::string, ObserverModel> m;
  for (int i = 0; i < 10; ++i) {
    m["S1"].latent["S1-t" + std::to_string(i)] = mu_s1[i];
    m["S2"].latent["S2-t" + std::to_string(i)] = mu_s2[i];
  }
  for (int i = 0; i < 6; ++i) m["R"].latent[std::string("R-") + methods[i]] = mu_r[i];
  m["S1"].tie_threshold = m["S2"].tie_threshold = tie;
  // σ = 0.6: W ≈ 0.6–0.7, the concordance the thesis measured (Table 10.1).
  for (auto& [task, model] : m) model.sigma = 0.6;
  return m;
}

json rate_json(const Rate& r) {
  return {{"rejections", r.k},      {"pairs", r.n},
          {"rate", r.rate},         {"ci95_low", r.ci_low},
          {"ci95_high", r.ci_high}, {"panel_se", r.panel_se},
          {"panels", r.panels},     {"any_rejection", r.any_rejection}};
}

double mean_of(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}
double se_of(const std::vector<double>& v) {
  const double m = mean_of(v);
  double ss = 0;
  for (double x : v) ss += (x - m) * (x - m);
  return std::sqrt(ss / static_cast<double>(v.size() - 1) / static_cast<double>(v.size()));
}

double share_at_least(const std::vector<double>& v, double x) {
  return static_cast<double>(std::count_if(v.begin(), v.end(), [&](double r) { return r >= x; })) /
         static_cast<double>(v.size());
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t panels = 1000, observers = 50, scale_panels = 100, threads = 8;
  std::uint64_t seed = 1;
  fs::path work = fs::temp_directory_path() /
                  ("percept-null-calibration-" + std::to_string(std::random_device{}()));
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--panels")
      panels = std::stoul(v);
    else if (a == "--observers")
      observers = std::stoul(v);
    else if (a == "--scale-panels")
      scale_panels = std::stoul(v);
    else if (a == "--threads")
      threads = std::stoul(v);
    else if (a == "--seed")
      seed = std::stoull(v);
    else if (a == "--work")
      work = v;
    else {
      std::cerr << "unknown option " << a << "\n";
      return 2;
    }
  }
  json report = {{"observers_per_panel", observers}, {"alpha", 0.05}, {"seed", seed}};
  const std::vector<std::string> column_tasks = {"S1", "S2"}, row_tasks = {"R"};

  // Null panels (--panels 0 skips them).
  if (panels > 0) {
    std::map<std::string, ObserverModel> models;
    for (const char* task : {"S1", "S2"}) models[task].tie_threshold = tie;
    models["R"] = ObserverModel{};
    ServedStudy study(work / "null");
    RunOptions o;
    o.observers = panels * observers;
    o.threads = threads;
    o.seed = seed;
    o.tag = "thurstone-null";
    const auto stats = study.run_observers(models, o);
    const auto t0 = std::chrono::steady_clock::now();
    const auto participants = percept::analysis::read_responses(study.export_responses().string());
    study.stop();
    const auto results = analyse_panels(
        participants, percept::analysis::read_manifest(study.manifest().string()), observers);
    const double analysis_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    json null = {{"panels", results.size()},
                 {"participants", stats.participants},
                 {"answers", stats.answers},
                 {"serve_seconds", stats.seconds},
                 {"answers_per_s", static_cast<double>(stats.answers) / stats.seconds},
                 {"export_and_analysis_seconds", analysis_s}};
    for (const auto& [name, tasks] : std::map<std::string, std::vector<std::string>>{
             {"all", {}}, {"column_ranking", column_tasks}, {"row_ranking", row_tasks}}) {
      null[name] = {
          {"signed_rank", rate_json(rejection_rate(results, Count::signed_rank, tasks))},
          {"rank_sum", rate_json(rejection_rate(results, Count::rank_sum, tasks))},
          {"signed_rank_holm", rate_json(rejection_rate(results, Count::signed_rank_holm, tasks))},
          {"rank_sum_holm", rate_json(rejection_rate(results, Count::rank_sum_holm, tasks))}};
    }
    for (const char* task : {"S1", "S2", "R"}) {
      std::vector<double> w;
      for (const auto& p : results) w.push_back(p.W.at(task));
      null["W"][task] = {{"mean", mean_of(w)},
                         {"se", se_of(w)},
                         {"expected", 1.0 / static_cast<double>(observers)}};
    }
    report["null"] = null;
    std::cout << "null: " << null.dump() << std::endl;
  }

  // Scale panels.
  if (scale_panels > 0) {
    const auto models = scale_models();
    ServedStudy study(work / "scale");
    RunOptions o;
    o.observers = scale_panels * observers;
    o.threads = threads;
    o.seed = seed + 1;
    const auto stats = study.run_observers(models, o);
    const auto participants = percept::analysis::read_responses(study.export_responses().string());
    study.stop();
    const auto manifest = percept::analysis::read_manifest(study.manifest().string());
    percept::analysis::StudyOptions so;
    so.bootstrap = 0;
    std::map<std::string, std::vector<double>> w, r_z, r_cv;
    for (std::size_t s = 0; s + observers <= participants.size(); s += observers) {
      const std::vector<percept::analysis::Participant> panel(
          participants.begin() + static_cast<std::ptrdiff_t>(s),
          participants.begin() + static_cast<std::ptrdiff_t>(s + observers));
      const auto res = percept::analysis::analyze_study(panel, manifest, {}, so);
      for (const auto& t : res.tasks) {
        const std::string& task = t.task;
        const auto& scale = t.scale.value();
        std::vector<double> mu, z, cv;
        for (std::size_t i = 0; i < t.items.size(); ++i) {
          mu.push_back(models.at(task).latent.at(t.items[i]));
          z.push_back(scale.thesis.z[i]);
          cv.push_back(scale.case_v.scale_z[i]);
        }
        w[task].push_back(t.kendall_w.error ? std::nan("") : t.kendall_w.W);
        r_z[task].push_back(percept::analysis::pearson(mu, z).r);
        r_cv[task].push_back(percept::analysis::pearson(mu, cv).r);
      }
    }
    json scale = {{"panels", w["R"].size()}, {"serve_seconds", stats.seconds}};
    for (const auto& [task, model] : models) {
      std::vector<std::string> ids;
      std::vector<double> mu;
      for (const auto& [id, v] : model.latent) {
        ids.push_back(id);
        mu.push_back(v);
      }
      const auto mc =
          monte_carlo_kendall_w(ids, model, task == "R" ? 1 : 3, observers, 20000, seed + 7);
      json e = {{"W_mean", mean_of(w[task])},
                {"W_se", se_of(w[task])},
                {"W_expected_monte_carlo", mc.mean},
                {"W_expected_monte_carlo_se", mc.sd / std::sqrt(20000.0)},
                {"W_sd", mc.sd},
                {"r_thesis_z_mean", mean_of(r_z[task])},
                {"r_thesis_z_min", *std::min_element(r_z[task].begin(), r_z[task].end())},
                {"r_case_v_mean", mean_of(r_cv[task])},
                {"r_case_v_min", *std::min_element(r_cv[task].begin(), r_cv[task].end())},
                {"share_r_thesis_z_ge_0.98", share_at_least(r_z[task], 0.98)},
                {"share_r_case_v_ge_0.98", share_at_least(r_cv[task], 0.98)}};
      if (task == "R")
        e["W_expected_exact"] = expected_kendall_w_strict(mu, model.sigma, observers);
      scale[task] = e;
    }
    report["scale"] = scale;
    std::cout << "scale: " << scale.dump() << std::endl;
  }
  std::cout << report.dump(2) << std::endl;
  fs::remove_all(work);
}
