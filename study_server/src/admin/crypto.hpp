#pragma once
// The few primitives the server needs, from OpenSSL: unguessable tokens and a
// comparison whose time does not depend on where two secrets differ.
#include <cstddef>
#include <string>
#include <string_view>

#include "percept/core/sha256.hpp"

namespace percept::server::crypto {

std::string random_hex(std::size_t bytes);  // from the OS CSPRNG (RAND_bytes)
using percept::sha256_hex;                  // core/, OpenSSL EVP
bool constant_time_equal(std::string_view a, std::string_view b);

}  // namespace percept::server::crypto
