// The study definitions of the thesis studies (study_server/studies/) load: every text in both
// languages, every task well formed. Their manifests are stand-ins made from the item ids.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>

#include "percept/core/errors.hpp"
#include "percept/server/kinds/questionnaire.hpp"
#include "percept/server/kinds/ranking.hpp"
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
    for (const auto& example : task.value("examples", nlohmann::json::array()))
      if (seen.insert(example["item"].get<std::string>()).second) {
        std::ofstream(dir / "example.bin") << "x";
        items.push_back({{"id", example["item"]},
                         {"kind", "still"},
                         {"files", {{"image", {{"path", "example.bin"}}}}}});
      }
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
  EXPECT_EQ(spec_of<RankingSpec>(frac.task("S2")).max_per_column, 3);
  const Study part1 = load_template("regions-part1.study.json", dir / "p1");
  const Study part2 = load_template("regions-part2.study.json", dir / "p2");
  int rankings1 = 0, rankings2 = 0;
  for (const auto& t : part1.tasks) rankings1 += t.is_ranking();
  for (const auto& t : part2.tasks) rankings2 += t.is_ranking();
  EXPECT_EQ(rankings1, 7);  // appendix C: 7 rankings in the first part
  EXPECT_EQ(rankings2, 4);  // and 4 in the second, with pleasantness
  EXPECT_EQ(part2.task("pleasantness-1").criterion, "pleasantness");
  for (const Study* s : {&part1, &part2}) {  // Appendix C's flatness figure, made by the renderer
    const auto& flat = spec_of<RankingSpec>(s->task(s == &part1 ? "flatness-1" : "flatness-3"));
    ASSERT_EQ(flat.examples.size(), 2u);
    EXPECT_EQ(flat.examples[0].item, "example-flat");
    EXPECT_EQ(flat.examples[1].caption.at("en"),
              "looks three-dimensional: the pattern follows the surface");
  }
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

// The keys of issue #15: each mistake is refused naming its JSON path.
TEST(StudyTemplates, DisplayEndsCatchAndExamplesAreChecked) {
  const fs::path dir = test::temp_dir("badstudy15");
  const Study good = load_template("regions-part2.study.json", dir);
  EXPECT_EQ(spec_of<RankingSpec>(good.task("flatness-3")).end_first.at("fr"), "la moins plate");
  EXPECT_EQ(spec_of<RankingSpec>(good.task("pleasantness-1")).end_last.at("en"), "most pleasant");
  EXPECT_EQ(good.display.scale, 1);
  EXPECT_FALSE(good.display.phones);  // the thesis studies ask for a computer
  EXPECT_EQ(good.display.min_viewport[0], 1312);
  EXPECT_FALSE(good.log_events);
  // One confidence question per criterion, each option labelled in both languages.
  const auto& questions = spec_of<QuestionnaireSpec>(good.task("questionnaire")).questions;
  ASSERT_GE(questions.size(), 4u);
  EXPECT_EQ(questions[0].id, "confidence_flatness");
  EXPECT_EQ(questions[3].id, "confidence_pleasantness");
  EXPECT_EQ(questions[0].options[1].value, "low");
  EXPECT_EQ(questions[0].options[1].label.at("fr"), "faible");
  const auto original = nlohmann::json::parse(std::ifstream(dir / "study.json"));
  const auto refused = [&](const std::function<void(nlohmann::json&)>& edit,
                           const std::string& where, const std::string& what) {
    auto def = original;
    edit(def);
    std::ofstream(dir / "study.json") << def.dump(1);
    try {
      load_study(dir);
      ADD_FAILURE() << "accepted: " << where;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refused([](auto& d) { d["tasks"][0].erase("ends"); }, "/tasks/0", "ends");
  refused([](auto& d) { d["tasks"][0]["ends"]["last"].erase("fr"); }, "/tasks/0/ends/last", "fr");
  refused([](auto& d) { d["texts"].erase("contact"); }, "/texts", "contact");
  const auto last = original["tasks"].size() - 1;  // the questionnaire
  refused([&](auto& d) { d["tasks"][last]["questions"][0]["options"][0] = "very low"; },
          "/tasks/" + std::to_string(last) + "/questions/0/options/0", "label");
  refused([&](auto& d) { d["tasks"][last]["questions"][0]["options"][0]["label"].erase("fr"); },
          "/tasks/" + std::to_string(last) + "/questions/0/options/0/label", "fr");
  refused([&](auto& d) { d["tasks"][last]["questions"][0]["options"][1]["value"] = "very low"; },
          "/tasks/" + std::to_string(last) + "/questions/0/options/1", "duplicate option");
  refused([](auto& d) { d["texts"].erase("data_notice"); }, "/texts", "data_notice");
  refused([](auto& d) { d["display"] = {{"scale", 1.5}}; }, "/display/scale", "");
  refused([](auto& d) { d["display"] = {{"scale", 0}}; }, "/display", "scale");
  refused([](auto& d) { d["display"] = {{"min_viewport", {1024}}}; }, "/display", "min_viewport");
  refused([](auto& d) { d["display"] = {{"dpi", 96}}; }, "/display", "dpi");
  refused([](auto& d) { d["log_events"] = "yes"; }, "/log_events", "");
  refused([](auto& d) { d["tasks"][4]["ends"] = d["tasks"][0]["ends"]; }, "/tasks/4", "ends");
  refused(
      [](auto& d) {
        d["tasks"][0]["catch"] = {{"expected", {{"indoor_still-shower_door"}}}};
      },
      "/tasks/0/catch", "every item");
  refused(
      [](auto& d) {
        d["tasks"][0]["catch"] = {{"expected", nlohmann::json::array()}, {"tolerance", -1}};
        for (const auto& id : d["tasks"][0]["items"])
          d["tasks"][0]["catch"]["expected"].push_back({id});
      },
      "/tasks/0/catch/tolerance", "");
  refused(
      [](auto& d) {
        d["tasks"][0]["examples"] = {
            {{"item", "indoor-npr_gabor"}, {"caption", {{"en", "a"}, {"fr", "b"}}}}};
      },
      "/tasks/0/examples/0/item", "still");
  refused(
      [](auto& d) {
        d["tasks"][0]["examples"] = {{{"item", "nope"}}};
      },
      "/tasks/0/examples/0/item", "unknown item");

  auto def = original;  // a catch trial with ties and a tolerance loads
  def["tasks"][0]["catch"] = {{"expected", nlohmann::json::array()}, {"tolerance", 1}};
  def["tasks"][0]["catch"]["expected"].push_back(
      {def["tasks"][0]["items"][0], def["tasks"][0]["items"][1]});
  for (int i = 2; i < 6; ++i)
    def["tasks"][0]["catch"]["expected"].push_back({def["tasks"][0]["items"][i]});
  def["tasks"][0]["practice"] = true;
  def["display"] = {{"scale", 2}, {"min_viewport", {1366, 700}}, {"phones", false}};
  def["log_events"] = true;
  std::ofstream(dir / "study.json") << def.dump(1);
  const Study loaded = load_study(dir);
  EXPECT_TRUE(loaded.task("flatness-3").practice);
  const auto& caught = spec_of<RankingSpec>(loaded.task("flatness-3")).catch_trial;
  ASSERT_TRUE(caught);
  EXPECT_EQ(caught->tolerance, 1);
  EXPECT_EQ(caught->expected[0].size(), 2u);
  EXPECT_EQ(loaded.display.min_viewport[0], 1366);
  EXPECT_FALSE(loaded.display.phones);
  EXPECT_TRUE(loaded.log_events);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace percept::server
