// `percept analyze RESPONSES --out DIR`: the study-level analysis of a responses export.
#include <filesystem>
#include <memory>
#include <sstream>

#include "format.hpp"
#include "percept/analysis/kind_analysis.hpp"
#include "percept/analysis/study.hpp"
#include "percept/core/cli.hpp"
#include "percept/core/errors.hpp"
#include "percept/core/log.hpp"

namespace percept::analysis {
namespace {

struct AnalyzeArgs {
  std::string responses, out, manifest, metrics, study, pair_test = "rank-sum";
  double alpha = 0.05;
  bool holm = false, all_participants = false;
  std::size_t bootstrap = 200, power_simulations = 200;
  std::uint64_t seed = 1;
};

}  // namespace

void register_analyze_command(CLI::App& app) {
  auto* cmd = cli::add_verb(app, "analyze",
                            "Analyse a responses export into results.json, CSV tables and "
                            "report.html");
  auto a = std::make_shared<AnalyzeArgs>();
  cmd->add_option("RESPONSES", a->responses, "Responses export (JSON Lines, percept-responses/1)")
      ->required();
  cmd->add_option("--out", a->out, "Output folder (created if needed)")->required();
  cmd->add_option("--manifest", a->manifest, "Stimulus manifest.json (item labels and groups)");
  cmd->add_option("--study", a->study,
                  "Study folder: study.json gives the tasks' order and words; its manifest.json "
                  "the labels unless --manifest is given");
  cmd->add_option("--metrics", a->metrics,
                  "metrics.csv (header item,<metric>...) to correlate with the z-scores");
  cmd->add_option("--alpha", a->alpha, "Significance level of the pairwise tests")
      ->capture_default_str();
  cmd->add_flag("--holm", a->holm, "Holm-correct the pairwise p-values");
  cmd->add_option("--pair-test", a->pair_test,
                  "Test that draws the similarity groups: rank-sum (thesis) or signed-rank")
      ->capture_default_str();
  cmd->add_option("--bootstrap", a->bootstrap, "Case V bootstrap resamples")->capture_default_str();
  cmd->add_option("--seed", a->seed, "Case V bootstrap seed")->capture_default_str();
  cmd->add_option("--power-simulations", a->power_simulations,
                  "Simulated studies per task for the post-hoc power (0: none)")
      ->capture_default_str();
  cmd->add_flag("--all-participants", a->all_participants,
                "Include active and abandoned participants (default: completed only)");
  cmd->callback([a] {
    if (a->pair_test != "rank-sum" && a->pair_test != "signed-rank")
      throw UsageError("--pair-test must be rank-sum or signed-rank, not '" + a->pair_test + "'");
    if (!(a->alpha > 0 && a->alpha < 1)) throw UsageError("--alpha must be between 0 and 1");
    StudyOptions o;
    o.alpha = a->alpha;
    o.holm = a->holm;
    o.pair_test = a->pair_test == "rank-sum" ? PairTest::rank_sum : PairTest::signed_rank;
    o.bootstrap = a->bootstrap;
    o.seed = a->seed;
    o.all_participants = a->all_participants;
    o.power_simulations = a->power_simulations;
    const auto participants = read_responses(a->responses);
    std::map<std::string, ManifestItem> manifest;
    std::string manifest_path = a->manifest;
    if (!a->study.empty()) {
      const std::filesystem::path dir(a->study);
      auto def = read_study((dir / "study.json").string());
      o.task_order = std::move(def.task_order);
      o.task_words = std::move(def.task_words);
      if (manifest_path.empty() && std::filesystem::exists(dir / "manifest.json"))
        manifest_path = (dir / "manifest.json").string();
    }
    if (!manifest_path.empty()) manifest = read_manifest(manifest_path);
    MetricTable metrics;
    if (!a->metrics.empty()) metrics = read_metrics_csv(a->metrics);
    log::info("analysing " + std::to_string(participants.size()) + " participants");
    const auto results = analyze_study(participants, manifest, metrics, o);
    const auto files = write_study_outputs(results, a->out);
    nlohmann::json summary{{"out", a->out}, {"files", files}, {"tasks", nlohmann::json::array()}};
    std::ostringstream text;
    text << "wrote " << files.size() << " files to " << a->out << " (report.html)\n";
    for (const auto& t : results.tasks) {
      const auto& w = t.kendall_w;
      summary["tasks"].push_back({{"task", t.task},
                                  {"judges", t.judges},
                                  {"items", t.items.size()},
                                  {"W", w.error ? nlohmann::json() : nlohmann::json(w.W)},
                                  {"p", w.error ? nlohmann::json() : nlohmann::json(w.p)}});
      text << "task " << t.task << ": " << t.judges << (t.judges == 1 ? " judge, " : " judges, ")
           << t.items.size() << (t.items.size() == 1 ? " item" : " items")
           << ", W = " << (w.error ? "undefined" : cli_util::fmt(w.W)) << "\n";
    }
    for (const auto& hook : kind_analyses())
      if (const auto block = results.kind_blocks.find(hook.kind);
          hook.text_summary && block != results.kind_blocks.end())
        text << hook.text_summary(block->second);
    cli::print_result(summary, text.str());
  });
}

}  // namespace percept::analysis
