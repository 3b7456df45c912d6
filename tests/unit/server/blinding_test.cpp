// Blinding at the API (issue #15): over real HTTP, nothing the participant receives names an
// item, label, group, file or condition of the manifest; answers sent with the opaque ids are
// stored and exported with the real ones; a restart on the same database keeps every id.
#include <gtest/gtest.h>

#include <regex>
#include <set>

#include "process.hpp"
#include "study_client.hpp"

namespace percept::test {
namespace {

class BlindingTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    work = new fs::path(temp_dir("blinding"));
    make_study(*work / "study", "rows");
    manifest = new nlohmann::json(nlohmann::json::parse(slurp(*work / "study/manifest.json")));
    definition = new nlohmann::json(nlohmann::json::parse(slurp(*work / "study/study.json")));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*work);
    delete work;
    delete manifest;
    delete definition;
  }

  // Every word of the manifest and definition the participant must never see.
  static std::set<std::string> secrets() {
    std::set<std::string> out;
    for (const auto& item : (*manifest)["items"]) {
      out.insert(item["id"].get<std::string>());
      out.insert(item["label"].get<std::string>());
      out.insert(item["group"].get<std::string>());
      for (const auto& [role, f] : item["files"].items()) {
        const std::string path = f["path"];
        std::size_t start = 0;
        while (start < path.size()) {
          const auto slash = path.find('/', start);
          out.insert(path.substr(start, slash == std::string::npos ? slash : slash - start));
          if (slash == std::string::npos) break;
          start = slash + 1;
        }
      }
    }
    for (const auto& c : (*definition)["conditions"]) out.insert(c["id"].get<std::string>());
    return out;
  }

  static void expect_blind(const Reply& r, const std::string& what) {
    std::string all = r.body;
    for (const auto& [k, v] : r.headers) all += "\n" + k + ": " + v;
    for (const auto& word : secrets())
      EXPECT_EQ(all.find(word), std::string::npos) << what << " shows '" << word << "':\n" << all;
  }

  // Manifest file path → its bytes, to tell which real item an opaque URL serves.
  static std::string real_item_of(unsigned short port, const std::string& url) {
    const std::string bytes = request(port, "GET", url).body;
    for (const auto& item : (*manifest)["items"])
      for (const auto& [role, f] : item["files"].items())
        if (slurp(*work / "study" / f["path"].get<std::string>()) == bytes) return item["id"];
    return "";
  }

  static inline fs::path* work = nullptr;
  static inline nlohmann::json* manifest = nullptr;
  static inline nlohmann::json* definition = nullptr;
};

TEST_F(BlindingTest, NothingRevealsTheConditionAndExportKeepsRealIds) {
  const fs::path db = *work / "db.sqlite";
  ServerProcess server(*work / "study", db, *work);
  const unsigned short port = server.port;

  const Reply study = request(port, "GET", "/api/study");
  ASSERT_EQ(study.status, 200);
  expect_blind(study, "/api/study");
  const Reply created = request(port, "POST", "/api/session", R"({"language": "fr"})");
  ASSERT_EQ(created.status, 201) << created.body;
  expect_blind(created, "POST /api/session");
  const auto j = nlohmann::json::parse(created.body);
  const Session s{j["token"], j["state"]};
  const Reply state = request(port, "GET", "/api/state", "", s.auth());
  expect_blind(state, "/api/state");

  const std::regex opaque_id("i[0-9a-f]{16}");
  const std::regex opaque_url("/stimuli/[0-9a-f]{32}\\.(png|mp4|webm)");
  const auto& flatness = s.state["tasks"][0];
  ASSERT_EQ(flatness["id"], "flatness");
  std::set<std::string> ids;
  for (const auto& item : flatness["items"]) {
    EXPECT_TRUE(std::regex_match(item["id"].get<std::string>(), opaque_id)) << item;
    ids.insert(item["id"].get<std::string>());
    for (const auto& [role, url] : item["files"].items()) {
      EXPECT_TRUE(std::regex_match(url.get<std::string>(), opaque_url)) << url;
      const Reply file = request(port, "GET", url.get<std::string>());
      ASSERT_EQ(file.status, 200) << url;
      EXPECT_EQ(file.header("Cache-Control"), "public, max-age=31536000, immutable");
      EXPECT_EQ(std::to_string(file.body.size()), item["bytes"][role].dump()) << role;
      expect_blind(Reply{200, "", file.headers}, url);  // headers only: the body is the file
      const Reply part = request(port, "GET", url.get<std::string>(), "", {{"Range", "bytes=2-9"}});
      EXPECT_EQ(part.status, 206);
      EXPECT_EQ(part.body, file.body.substr(2, 8));
    }
    EXPECT_EQ(item["width"], 64);
    EXPECT_EQ(item["height"], 48);
  }
  EXPECT_EQ(ids.size(), 6u);
  EXPECT_EQ(request(port, "GET", "/stimuli/img/s_0.png").status, 404) << "no real paths";
  ASSERT_EQ(flatness["examples"].size(), 1u);
  EXPECT_EQ(real_item_of(port, flatness["examples"][0]["image"]), "example-flat");

  // Bad answers: every message names only what the page was given.
  auto bad = valid_answer(flatness, "trial-blind-bad1");
  bad["ranking"][0][0] = "i0000000000000000";
  const Reply unknown = request(port, "POST", "/api/answer", bad.dump(), s.auth());
  EXPECT_EQ(unknown.status, 422);
  EXPECT_NE(unknown.body.find("i0000000000000000"), std::string::npos) << unknown.body;
  expect_blind(unknown, "an unknown id");
  bad = valid_answer(flatness, "trial-blind-bad2");
  bad["ranking"][1][0] = bad["ranking"][0][0];
  expect_blind(request(port, "POST", "/api/answer", bad.dump(), s.auth()), "a repeated id");
  bad = valid_answer(flatness, "trial-blind-bad3");
  bad["ranking"].erase(5);
  expect_blind(request(port, "POST", "/api/answer", bad.dump(), s.auth()), "a missing id");
  expect_blind(request(port, "GET", "/stimuli/0123"), "a 404");

  // The real answer: the page's order, and one event naming an item.
  auto answer = valid_answer(flatness, "trial-blind-ok1");
  const std::string moved = flatness["items"][2]["id"];
  answer["events"] = {{{"t", 1200}, {"type", "move"}, {"item", moved}, {"to", "3"}}};
  const Reply ok = request(port, "POST", "/api/answer", answer.dump(), s.auth());
  ASSERT_EQ(ok.status, 200) << ok.body;
  expect_blind(ok, "an answer's reply");
  // An event naming an unknown item: the answer is stored, the events left out and the refusal
  // kept (docs/formats.md), naming the id as sent.
  auto odd_event = valid_answer(s.state["tasks"][1], "trial-blind-event");
  odd_event["events"] = {{{"t", 5}, {"type", "move"}, {"item", "i1111111111111111"}}};
  const Reply bad_event = request(port, "POST", "/api/answer", odd_event.dump(), s.auth());
  EXPECT_EQ(bad_event.status, 200) << bad_event.body;
  expect_blind(bad_event, "an unknown event item");

  // Restart on the same database: the same ids and URLs.
  server.stop(SIGTERM);
  ServerProcess again(*work / "study", db, *work);
  const Reply resumed = request(again.port, "GET", "/api/state", "", s.auth());
  ASSERT_EQ(resumed.status, 200);
  const auto tasks_after = nlohmann::json::parse(resumed.body)["tasks"];
  ASSERT_EQ(tasks_after.size(), s.state["tasks"].size());
  for (std::size_t i = 0; i < tasks_after.size(); ++i) {
    EXPECT_EQ(tasks_after[i].value("items", nlohmann::json()),
              s.state["tasks"][i].value("items", nlohmann::json()))
        << "a restart keeps every opaque id and URL";
    EXPECT_EQ(tasks_after[i].value("examples", nlohmann::json()),
              s.state["tasks"][i].value("examples", nlohmann::json()));
  }

  const auto exported = run_percept({"export", "--db", db.string()});
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  const auto p = nlohmann::json::parse(exported.out.substr(0, exported.out.find('\n')));
  const auto& ranking = p["trials"][0]["ranking"];
  ASSERT_EQ(ranking.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i)
    EXPECT_EQ(ranking[i][0],
              real_item_of(again.port, flatness["items"][i]["files"]["image"].get<std::string>()))
        << "position " << i + 1 << " exported as the real id the page showed there";
  EXPECT_EQ(p["trials"][0]["events"][0]["item"],
            real_item_of(again.port, flatness["items"][2]["files"]["image"].get<std::string>()));
  EXPECT_EQ(p["assignment"]["condition"], "part2");
}

}  // namespace
}  // namespace percept::test
