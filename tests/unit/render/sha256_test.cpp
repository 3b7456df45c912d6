// SHA-256 against the FIPS 180-2 test vectors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "percept/render/patterns/sha256.hpp"

namespace pt = percept::render::patterns;

TEST(Sha256, FipsVectors) {
  EXPECT_EQ(pt::sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(pt::sha256_hex("abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(pt::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, FileEqualsBytes) {
  const auto file = std::filesystem::temp_directory_path() / "percept_sha256_test.bin";
  std::string bytes(200000, 'a');  // more than one read buffer
  { std::ofstream(file, std::ios::binary) << bytes; }
  EXPECT_EQ(pt::sha256_file(file), pt::sha256_hex(bytes));
  std::filesystem::remove(file);
  EXPECT_THROW(pt::sha256_file(file), std::runtime_error);
}
