// The study definitions of the thesis studies (study_server/studies/) load: every text in both
// languages, every task well formed. Their manifests are stand-ins made from the item ids.
#include <gtest/gtest.h>

#include <fstream>

#include "percept/core/errors.hpp"
#include "percept/server/study.hpp"
#include "server_process.hpp"

namespace percept::server {
namespace {
namespace fs = std::filesystem;

Study load_template(const std::string& name, const fs::path& dir) {
  const fs::path src = fs::path(PERCEPT_SOURCE_DIR) / "study_server/studies" / name;
  fs::create_directories(dir);
  fs::copy_file(src, dir / "study.json");
  const auto def = nlohmann::json::parse(std::ifstream(src));
  nlohmann::json items = nlohmann::json::array();
  std::set<std::string> seen;
  for (const auto& task : def["tasks"]) {
    if (!task.contains("items")) continue;
    const bool still = task.value("criterion", "") == "flatness";
    const bool pair = task["type"] == "column_ranking";
    for (const auto& id : task["items"]) {
      if (!seen.insert(id.get<std::string>()).second) continue;
      const std::string file = id.get<std::string>() + ".bin";
      std::ofstream(dir / file) << "x";
      nlohmann::json files = pair    ? nlohmann::json{{"pair", {{"path", file}}},
                                                   {"original", {{"path", file}}},
                                                   {"distorted", {{"path", file}}}}
                             : still ? nlohmann::json{{"image", {{"path", file}}}}
                                     : nlohmann::json{{"mp4", {{"path", file}}}};
      items.push_back({{"id", id},
                       {"kind", pair    ? "pair"
                                : still ? "still"
                                        : "video"},
                       {"files", files}});
    }
  }
  std::ofstream(dir / "manifest.json") << nlohmann::json{
      {"format", "percept-manifest/1"},
      {"study_id", def["id"]},
      {"items", items}}.dump();
  return load_study(dir);
}

TEST(StudyTemplates, ThesisStudiesLoad) {
  const fs::path dir = test::temp_dir("templates");
  const Study frac = load_template("fractalization.study.json", dir / "frac");
  EXPECT_EQ(frac.conditions.size(), 2u);
  EXPECT_EQ(frac.task("S1").items.size(), 10u);
  EXPECT_EQ(frac.task("S2").max_per_column, 3);
  const Study part1 = load_template("regions-part1.study.json", dir / "p1");
  const Study part2 = load_template("regions-part2.study.json", dir / "p2");
  int rankings1 = 0, rankings2 = 0;
  for (const auto& t : part1.tasks) rankings1 += t.is_ranking();
  for (const auto& t : part2.tasks) rankings2 += t.is_ranking();
  EXPECT_EQ(rankings1, 7);  // appendix C: 7 rankings in the first part
  EXPECT_EQ(rankings2, 4);  // and 4 in the second, with pleasantness
  EXPECT_EQ(part2.task("pleasantness-1").criterion, "pleasantness");
  for (const Study* s : {&frac, &part1, &part2})
    for (const auto& [key, text] : s->texts) {
      EXPECT_FALSE(text.at("en").empty()) << key;
      EXPECT_FALSE(text.at("fr").empty()) << key;
    }
  EXPECT_NE(part1.texts.at("consent").at("en").find("no two items in a single column"),
            std::string::npos);
  fs::remove_all(dir);
}

TEST(StudyTemplates, BadDefinitionsAreRefusedWithTheirPlace) {
  const fs::path dir = test::temp_dir("badstudy");
  load_template("fractalization.study.json", dir);
  auto def = nlohmann::json::parse(std::ifstream(dir / "study.json"));
  def["tasks"][0]["items"][0] = "S1-unknown";
  std::ofstream(dir / "study.json") << def.dump(1);
  try {
    load_study(dir);
    FAIL() << "an unknown item must be refused";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/tasks/0/items"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown item 'S1-unknown'"), std::string::npos)
        << e.what();
  }
  def = nlohmann::json::parse(std::ifstream(fs::path(PERCEPT_SOURCE_DIR) /
                                            "study_server/studies/fractalization.study.json"));
  def["tasks"][0]["colour"] = "red";
  std::ofstream(dir / "study.json") << def.dump(1);
  EXPECT_THROW(load_study(dir), ConfigError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace percept::server
