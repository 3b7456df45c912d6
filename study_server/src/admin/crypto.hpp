#pragma once
// The few primitives the server needs, from OpenSSL: unguessable tokens, SHA-256 and a
// comparison whose time does not depend on where two secrets differ.
#include <cstddef>
#include <string>
#include <string_view>

namespace percept::server::crypto {

std::string random_hex(std::size_t bytes);  // from the OS CSPRNG (RAND_bytes)
std::string sha256_hex(std::string_view data);
bool constant_time_equal(std::string_view a, std::string_view b);

}  // namespace percept::server::crypto
