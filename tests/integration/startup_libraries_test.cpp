// Each verb loads only what it uses (docs/architecture.md, "How verbs are loaded"): the shared
// libraries the dynamic linker maps while `percept` runs (LD_DEBUG=files, across its execs and
// dlopens) hold no OpenImageIO, OpenCV, OpenGL or PostgreSQL for --version, `stats kendall-w`
// and `metric psnr`, no libpq for `serve` and `export` on SQLite, and --version maps the C++
// runtime alone. Structure, not time: the timings are bench/startup's.
#include <stdlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "gray_png.hpp"
#include "percept/server/sqlite_store.hpp"
#include "process.hpp"

namespace fs = std::filesystem;
using percept::test::write_gray_png;

namespace {

fs::path temp_dir() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("percept-startup-" + std::to_string(getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

// The base names of every object the dynamic linker mapped while `args` ran.
std::set<std::string> mapped_libraries(const std::vector<std::string>& args, int exit_code = 0) {
  setenv("LD_DEBUG", "files", 1);
  const auto r = percept::test::run_percept(args);
  unsetenv("LD_DEBUG");
  EXPECT_EQ(r.exit_code, exit_code) << r.err;
  std::set<std::string> names;
  static const std::regex mapped(
      R"(file=(\S+) \[\d+\];\s+(generating link map|needed by|dynamically loaded by))");
  for (std::sregex_iterator it(r.err.begin(), r.err.end(), mapped), end; it != end; ++it)
    names.insert(fs::path((*it)[1].str()).filename().string());
  // The check means something only if LD_DEBUG reported: the C library is always mapped.
  EXPECT_TRUE(names.count("libc.so.6")) << "LD_DEBUG=files printed no libraries:\n" << r.err;
  return names;
}

void expect_none_heavy(const std::set<std::string>& names, const std::string& command) {
  for (const auto& name : names)
    for (const char* heavy : {"libOpenImageIO", "libopencv_", "libOSMesa", "libGL", "libEGL",
                              "libglfw", "libpq", "libavcodec"})
      EXPECT_EQ(name.rfind(heavy, 0), std::string::npos) << command << " maps " << name;
}

}  // namespace

TEST(StartupLibraries, VersionMapsOnlyTheCxxRuntime) {
  const auto names = mapped_libraries({"--version"});
  const std::set<std::string> runtime = {"libstdc++.so.6", "libm.so.6", "libgcc_s.so.1",
                                         "libc.so.6", "ld-linux-x86-64.so.2"};
  for (const auto& name : names) EXPECT_TRUE(runtime.count(name)) << "--version maps " << name;
}

TEST(StartupLibraries, KendallWMapsNoImageGlOrDatabaseLibrary) {
  const fs::path csv = temp_dir() / "ranks.csv";
  std::ofstream(csv) << "A,B,C,D\n1,2,3,4\n2,1,3,4\n1,3,2,4\n1,2,4,3\n";
  expect_none_heavy(mapped_libraries({"stats", "kendall-w", csv.string()}), "stats kendall-w");
}

// The PostgreSQL store is a module that only a postgresql:// location loads.
TEST(StartupLibraries, ServeAndExportOnSqliteMapNoLibpq) {
  const fs::path db = temp_dir() / "study.sqlite";
  fs::remove(db);
  { percept::server::SqliteStore created(db); }
  const auto exported = mapped_libraries({"export", "--db", db.string()});
  expect_none_heavy(exported, "export --db study.sqlite");
  EXPECT_TRUE(exported.count("libsqlite3.so.0")) << "export read its database without SQLite?";
  // serve refuses a missing study (exit 1) after its executable and libraries are mapped.
  expect_none_heavy(
      mapped_libraries(
          {"serve", (temp_dir() / "no-study").string(), "--db", db.string(), "--port", "0"}, 1),
      "serve --db study.sqlite");
}

// A postgresql:// location loads the module and libpq (here: nothing listens on port 1).
TEST(StartupLibraries, APostgresqlLocationLoadsTheStoreModule) {
  const auto names = mapped_libraries({"export", "--db", "postgresql://percept@127.0.0.1:1/x"}, 1);
  EXPECT_TRUE(names.count("percept-store-postgresql.so"));
  EXPECT_TRUE(names.count("libpq.so.5"));
}

// Without a usable libpq the module cannot load: exit 1 with what is missing, no crash.
TEST(StartupLibraries, APostgresqlLocationWithoutLibpqIsAClearError) {
  const fs::path broken = temp_dir() / "broken-libpq";
  fs::create_directories(broken);
  std::ofstream(broken / "libpq.so.5") << "";  // found first, and not a library
  setenv("LD_LIBRARY_PATH", broken.c_str(), 1);
  const auto r = percept::test::run_percept({"export", "--db", "postgres://percept@127.0.0.1:1/x"});
  unsetenv("LD_LIBRARY_PATH");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot load the PostgreSQL store"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("libpq.so.5"), std::string::npos) << r.err;
}

TEST(StartupLibraries, PsnrReadsPngWithoutOpenImageIoOrOpenCv) {
  const fs::path a = temp_dir() / "a.png", b = temp_dir() / "b.png";
  write_gray_png(a, 32, 24, 0);
  write_gray_png(b, 32, 24, 5);
  const auto names = mapped_libraries({"metric", "psnr", a.string(), b.string()});
  expect_none_heavy(names, "metric psnr");
  EXPECT_TRUE(names.count("libpng16.so.16")) << "metric psnr read its PNGs without libpng?";
}

// The modules load when a verb needs them: WSNR's DFT maps OpenCV's core, not its optical flow.
TEST(StartupLibraries, WsnrLoadsOpenCvCoreOnlyWhenUsed) {
  const fs::path a = temp_dir() / "a.png", b = temp_dir() / "b.png";
  write_gray_png(a, 32, 24, 0);
  write_gray_png(b, 32, 24, 5);
  const auto names = mapped_libraries({"metric", "wsnr", a.string(), b.string()});
  bool core = false;
  for (const auto& name : names) {
    core |= name.rfind("libopencv_core", 0) == 0;
    EXPECT_EQ(name.rfind("libopencv_optflow", 0), std::string::npos) << name;
    EXPECT_EQ(name.rfind("libOpenImageIO", 0), std::string::npos) << name;
  }
  EXPECT_TRUE(core) << "metric wsnr computed its DFT without OpenCV?";
}
