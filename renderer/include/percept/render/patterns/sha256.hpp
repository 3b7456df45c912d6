#pragma once
// SHA-256 (OpenSSL's libcrypto EVP interface), as lowercase hex.
#include <filesystem>
#include <string>
#include <string_view>

namespace percept::render::patterns {

std::string sha256_hex(std::string_view bytes);
// Throws percept::RuntimeError naming the file when it cannot be read.
std::string sha256_file(const std::filesystem::path& file);

}  // namespace percept::render::patterns
