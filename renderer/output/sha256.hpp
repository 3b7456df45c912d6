#pragma once
// SHA-256 (OpenSSL EVP) as lowercase hex.
#include <filesystem>
#include <string>
#include <string_view>

namespace percept::render {
std::string sha256_hex(std::string_view data);
std::string sha256_file(const std::filesystem::path& file);
}  // namespace percept::render
