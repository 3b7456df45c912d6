#include "percept/core/config.hpp"

#include <gtest/gtest.h>

#include "percept/core/errors.hpp"

using percept::ConfigError;
using percept::config::Document;

namespace {

// The message of the ConfigError that `f` throws ("" if none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

const char* scene_text = R"({
  "name": "pitcher",
  "scenes": [
    {"camera": {"fov": 40}},
    {"camera": {"fov": 45}},
    {"camera": {"fov": "wide"}}
  ],
  "fps": 25
})";

}  // namespace

TEST(Config, ReadsTypedValuesAndDefaults) {
  auto doc = Document::parse(scene_text, "scene.json");
  auto root = doc.root();
  EXPECT_EQ(root.string("name"), "pitcher");
  EXPECT_EQ(root.integer("fps"), 25);
  EXPECT_DOUBLE_EQ(root.number("duration", 4.0), 4.0);
  auto scenes = root.array("scenes");
  ASSERT_EQ(scenes.size(), 3u);
  EXPECT_DOUBLE_EQ(scenes[1].object("camera").number("fov"), 45.0);
  EXPECT_EQ(scenes[1].path(), "/scenes/1");
}

TEST(Config, WrongTypeNamesFileLineColumnAndPath) {
  auto doc = Document::parse(scene_text, "scene.json");
  auto scenes = doc.root().array("scenes");
  const std::string message = error_of([&] { scenes[2].object("camera").number("fov"); });
  EXPECT_EQ(message, "scene.json:6:24: at /scenes/2/camera/fov: expected a number, got \"wide\"");
}

TEST(Config, MissingKeyPointsAtTheObject) {
  auto doc = Document::parse(R"({"a": {"b": 1}})", "x.json");
  const std::string message = error_of([&] { doc.root().object("a").string("c"); });
  EXPECT_EQ(message, "x.json:1:7: at /a: missing required key \"c\"");
}

TEST(Config, UnknownKeyIsRefusedWithSuggestion) {
  auto doc = Document::parse("{\n  \"fps\": 25,\n  \"duraton\": 3\n}", "typo.json");
  auto root = doc.root();
  root.integer("fps");
  root.number("duration", 4.0);
  const std::string message = error_of([&] { root.finish(); });
  EXPECT_EQ(message,
            "typo.json:3:14: at /duraton: unknown key \"duraton\" (did you mean \"duration\"?)");
}

TEST(Config, FinishAcceptsWhenAllKeysRead) {
  auto doc = Document::parse(R"({"a": 1, "b": [1, 2]})", "ok.json");
  auto root = doc.root();
  root.number("a");
  EXPECT_EQ(root.numbers("b"), (std::vector<double>{1, 2}));
  EXPECT_NO_THROW(root.finish());
}

TEST(Config, InvalidJsonNamesLineAndColumn) {
  const std::string message =
      error_of([] { Document::parse("{\n  \"a\": 1,\n  \"b\": ]\n}", "bad.json"); });
  EXPECT_EQ(message.rfind("bad.json:3:8: invalid JSON", 0), 0u) << message;
}

TEST(Config, OneOfListsChoices) {
  auto doc = Document::parse(R"({"method": "shower-door"})", "m.json");
  const std::string message = error_of([&] {
    doc.root().one_of("method", {"shower_door", "texture_mapping"});
  });
  EXPECT_EQ(message,
            "m.json:1:12: at /method: expected one of shower_door, texture_mapping, got "
            "\"shower-door\"");
}

TEST(Config, RangeAndIntegerChecks) {
  auto doc = Document::parse(R"({"fov": 200, "frames": 2.5, "n": 3.0})", "r.json");
  auto root = doc.root();
  EXPECT_EQ(error_of([&] { root.number_in("fov", 1, 179); }),
            "r.json:1:9: at /fov: expected a number in [1, 179], got 200");
  EXPECT_EQ(error_of([&] { root.integer("frames"); }),
            "r.json:1:24: at /frames: expected an integer, got 2.5");
  EXPECT_EQ(root.integer("n"), 3);
}

TEST(Config, KeysWithSlashesAndEscapesAreLocated) {
  auto doc = Document::parse(R"({"a/b": {"x\"y": "no"}})", "e.json");
  const std::string message = error_of([&] { doc.root().object("a/b").boolean("x\"y"); });
  EXPECT_EQ(message, "e.json:1:18: at /a~1b/x\"y: expected true or false, got \"no\"");
}

TEST(Config, MissingFileIsAClearError) {
  EXPECT_EQ(error_of([] { Document::load_file("/nonexistent/percept.json"); }),
            "/nonexistent/percept.json: cannot open the config file");
}
