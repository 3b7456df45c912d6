// Issue #16 item 4: the analysis treats an external method like the rendered ones (scale,
// groups) and names it: results.json lists it under external_methods (from the manifest's
// attributes.external) and report.html says which methods were external.
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "percept/analysis/study.hpp"

namespace fs = std::filesystem;
using nlohmann::json;
namespace pa = percept::analysis;

namespace {

TEST(ExternalReport, NamesTheExternalMethodsAndRanksThem) {
  std::random_device random;
  const fs::path dir =
      fs::temp_directory_path() / ("percept-ext-report-" + std::to_string(random()));
  fs::create_directories(dir);
  json items = json::array();
  for (const std::string m : {"shower_door", "texture_mapping", "mine"}) {
    json item = {{"id", "ball-" + m},
                 {"label", m == "mine" ? "My method" : m},
                 {"group", m},
                 {"kind", "video"},
                 {"attributes", {{"scene", "ball"}}}};
    if (m == "mine") item["attributes"]["external"] = true;
    items.push_back(item);
  }
  std::ofstream(dir / "manifest.json")
      << json{{"format", "percept-manifest/1"}, {"items", items}}.dump();
  const auto manifest = pa::read_manifest((dir / "manifest.json").string());
  EXPECT_TRUE(manifest.at("ball-mine").external);
  EXPECT_FALSE(manifest.at("ball-shower_door").external);

  // Twelve judges, the external method mostly first.
  std::vector<pa::Participant> participants;
  for (int j = 0; j < 12; ++j) {
    pa::Participant p;
    p.id = "p" + std::to_string(j);
    p.status = "completed";
    pa::Trial t;
    t.task = "rank-ball";
    t.type = "row_ranking";
    t.position = 1;
    t.ranking = j % 4 == 0 ? std::vector<std::vector<std::string>>{{"ball-texture_mapping"},
                                                                   {"ball-mine"},
                                                                   {"ball-shower_door"}}
                           : std::vector<std::vector<std::string>>{
                                 {"ball-mine"}, {"ball-texture_mapping"}, {"ball-shower_door"}};
    p.trials.push_back(t);
    participants.push_back(p);
  }
  const auto r = pa::analyze_study(participants, manifest, {}, {});
  ASSERT_EQ(r.external_methods.size(), 1u);
  EXPECT_EQ(r.external_methods[0].group, "mine");
  EXPECT_EQ(r.external_methods[0].label, "My method");
  const auto& task = r.tasks.at(0);
  ASSERT_EQ(task.items.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_EQ(task.external[i], task.items[i] == "ball-mine") << i;
  pa::write_study_outputs(r, (dir / "analysis").string());
  std::ifstream in(dir / "analysis" / "report.html");
  const std::string html{std::istreambuf_iterator<char>(in), {}};
  EXPECT_NE(html.find("External methods (frames rendered outside Percept"), std::string::npos);
  EXPECT_NE(html.find("My method (group <code>mine</code>)"), std::string::npos);
  fs::remove_all(dir);
}

TEST(ExternalReport, NoExternalMethodNoNote) {
  std::map<std::string, pa::ManifestItem> manifest;
  manifest["a"] = {"a", "A", "a", "video", "", false};
  manifest["b"] = {"b", "B", "b", "video", "", false};
  std::vector<pa::Participant> participants(6);
  for (auto& p : participants) {
    p.id = "p" + std::to_string(&p - participants.data());
    pa::Trial t;
    t.task = "t";
    t.position = 1;
    t.ranking = {{"a"}, {"b"}};
    p.trials.push_back(t);
  }
  const auto r = pa::analyze_study(participants, manifest, {}, {});
  EXPECT_TRUE(r.external_methods.empty());
  EXPECT_EQ(pa::render_report_html(r).find("External methods"), std::string::npos);
}

}  // namespace
