// The stimulus manifest (docs/formats.md "Stimulus manifest"): the one reader's rules and errors,
// and a writer whose bytes are the JSON the writers produced before (sorted keys, same indent).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "percept/core/errors.hpp"
#include "percept/formats/manifest.hpp"

namespace fs = std::filesystem;
namespace formats = percept::formats;

namespace {

class ManifestTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("percept_manifest_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& text) {
    std::ofstream(dir_ / "manifest.json") << text;
    return dir_ / "manifest.json";
  }
  std::string error_of(const std::string& text) {
    try {
      formats::read_manifest(write(text));
    } catch (const percept::ConfigError& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path dir_;
};

const char* two_items = R"j({
 "config_hash": "h",
 "format": "percept-manifest/1",
 "items": [
  {
   "attributes": {"loop": true, "scene": "s"},
   "files": {
    "frames": {"count": 3, "path": "s/frames/", "pattern": "frame_%04d.png"},
    "mp4": {"path": "s/a.mp4", "sha256": "ab"}
   },
   "group": "advection",
   "id": "s-advection",
   "kind": "video",
   "label": "Advection"
  },
  {"id": "p", "kind": "pair"}
 ],
 "percept_version": "0.1.0 (git x)",
 "study_id": "st"
})j";

}  // namespace

TEST_F(ManifestTest, ReadsTypedFields) {
  const auto m = formats::read_manifest(write(two_items));
  EXPECT_EQ(m.study_id, "st");
  EXPECT_EQ(m.config_hash, "h");
  ASSERT_EQ(m.items.size(), 2u);
  const auto& v = m.items[0];
  EXPECT_EQ(v.label, "Advection");
  EXPECT_EQ(v.attributes["scene"], "s");
  EXPECT_EQ(v.files.at("mp4").sha256, "ab");
  EXPECT_EQ(v.files.at("frames").count, 3);
  EXPECT_EQ(v.files.at("frames").pattern, "frame_%04d.png");
  EXPECT_EQ(m.items[1].label, "p");  // the id when absent
  EXPECT_EQ(m.items[1].group, "");
}

TEST_F(ManifestTest, WriterGivesTheWritersBytes) {
  // Items as the writers always wrote them (every key present): read, written, same bytes.
  const std::string text =
      R"({"config_hash":"h","format":"percept-manifest/1","items":[{"attributes":{"scene":"s"},"files":{"frames":{"count":3,"path":"f/","pattern":"frame_%04d.png"},"image":{"path":"a.png","sha256":"ab"}},"group":"g","id":"a","kind":"still","label":"A"}],"percept_version":"v","study_id":"st"})";
  const auto m = formats::read_manifest(write(text));
  const auto json = nlohmann::json::parse(text);
  for (int indent : {1, 2}) {
    formats::write_manifest(dir_ / "out.json", m, indent);
    std::ifstream in(dir_ / "out.json", std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    EXPECT_EQ(bytes.str(), json.dump(indent) + "\n");
  }
}

TEST_F(ManifestTest, ErrorsNameTheJsonPath) {
  EXPECT_NE(error_of(R"({"format": "percept-scene/1", "items": []})").find("at /format"),
            std::string::npos);
  const auto unknown = error_of(R"({"format": "percept-manifest/1", "items": [
    {"id": "a", "kind": "still", "lable": "typo"}]})");
  EXPECT_NE(unknown.find("/items/0"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("lable"), std::string::npos) << unknown;
  const auto kind =
      error_of(R"({"format": "percept-manifest/1", "items": [{"id": "a", "kind": "x"}]})");
  EXPECT_NE(kind.find("at /items/0/kind"), std::string::npos) << kind;
  const auto outside = error_of(R"({"format": "percept-manifest/1", "items": [
    {"id": "a", "kind": "still", "files": {"image": {"path": "../x.png"}}}]})");
  EXPECT_NE(outside.find("at /items/0/files/image/path"), std::string::npos) << outside;
}

TEST_F(ManifestTest, ReadersChecksNameTheirPath) {
  const auto m = formats::read_manifest(write(two_items));
  try {
    formats::fail(m, "/items/1/files", "a pair needs an 'original' file");
    FAIL();
  } catch (const percept::ConfigError& e) {
    // An absent key: the parent's line, the key's path.
    EXPECT_NE(std::string(e.what()).find("manifest.json:16:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("at /items/1/files: a pair"), std::string::npos)
        << e.what();
  }
  try {
    formats::fail(m, "/items/0/files/mp4/path", "file not found");
    FAIL();
  } catch (const percept::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("at /items/0/files/mp4/path: file not found"),
              std::string::npos)
        << e.what();
  }
}
