// Static files: the path checks that keep requests inside the served folder, Range parsing,
// MIME types (the CSV formula guard: tests/unit/formats/csv_test.cpp).
#include <gtest/gtest.h>

#include <fstream>

#include "http/static_files.hpp"
#include "server_process.hpp"

namespace percept::server::http {
namespace {
namespace fs = std::filesystem;

TEST(StaticFiles, DecodePath) {
  EXPECT_EQ(decode_path("/a%20b/c?x=1"), "/a b/c");
  EXPECT_EQ(decode_path("/%2e%2e/x"), "/../x");  // decoded, then refused by resolve_inside
  EXPECT_FALSE(decode_path("/a%00b"));
  EXPECT_FALSE(decode_path("/a%2"));
  EXPECT_FALSE(decode_path("/a%zz"));
}

TEST(StaticFiles, ResolveStaysInside) {
  const fs::path base = test::temp_dir("static");
  fs::create_directories(base / "root/sub");
  std::ofstream(base / "root/sub/a.png") << "x";
  std::ofstream(base / "secret.txt") << "secret";
  fs::create_symlink(base / "secret.txt", base / "root/link.txt");
  fs::create_symlink(base / "root/sub/a.png", base / "root/inner.png");
  const fs::path root = fs::canonical(base / "root");
  EXPECT_TRUE(resolve_inside(root, "sub/a.png"));
  EXPECT_TRUE(resolve_inside(root, "inner.png"));  // a symlink that stays inside is fine
  EXPECT_FALSE(resolve_inside(root, "../secret.txt"));
  EXPECT_FALSE(resolve_inside(root, "sub/../../secret.txt"));
  EXPECT_FALSE(resolve_inside(root, "link.txt"));  // symlink out
  EXPECT_FALSE(resolve_inside(root, (base / "secret.txt").string()));
  EXPECT_FALSE(resolve_inside(root, "sub"));  // a folder is not a file
  EXPECT_FALSE(resolve_inside(root, "sub\\..\\..\\secret.txt"));
  EXPECT_FALSE(resolve_inside(root, std::string("sub/a.png\0x", 11)));
  EXPECT_FALSE(resolve_inside(root, "missing.png"));
  fs::remove_all(base);
}

TEST(StaticFiles, Ranges) {
  const auto r = parse_range("bytes=0-9", 100);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->first, 0u);
  EXPECT_EQ(r->last, 9u);
  EXPECT_EQ(parse_range("bytes=90-", 100)->last, 99u);
  EXPECT_EQ(parse_range("bytes=-10", 100)->first, 90u);
  EXPECT_EQ(parse_range("bytes=50-1000", 100)->last, 99u);
  EXPECT_EQ(parse_range("bytes=-1000", 100)->first, 0u);
  EXPECT_FALSE(parse_range("bytes=100-", 100));  // past the end
  EXPECT_FALSE(parse_range("bytes=9-3", 100));
  EXPECT_FALSE(parse_range("bytes=0-1,5-6", 100));
  EXPECT_FALSE(parse_range("items=0-1", 100));
  EXPECT_FALSE(parse_range("bytes=a-b", 100));
  EXPECT_FALSE(parse_range("bytes=-0", 100));
  EXPECT_FALSE(parse_range("bytes=99999999999999999999-", 100));
}

TEST(StaticFiles, MimeTypes) {
  EXPECT_EQ(mime_type("a/b.mp4"), "video/mp4");
  EXPECT_EQ(mime_type("a/b.WEBM"), "video/webm");
  EXPECT_EQ(mime_type("x.png"), "image/png");
  EXPECT_EQ(mime_type("x.js"), "text/javascript; charset=utf-8");
  EXPECT_EQ(mime_type("x.unknown"), "application/octet-stream");
}

}  // namespace
}  // namespace percept::server::http
