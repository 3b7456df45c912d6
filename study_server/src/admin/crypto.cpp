#include "crypto.hpp"

#include <openssl/crypto.h>
#include <openssl/rand.h>

#include <vector>

#include "percept/core/errors.hpp"
#include "percept/core/sha256.hpp"

namespace percept::server::crypto {
namespace {
std::string to_hex(const unsigned char* p, std::size_t n) {
  static const char digits[] = "0123456789abcdef";
  std::string out(2 * n, '0');
  for (std::size_t i = 0; i < n; ++i) {
    out[2 * i] = digits[p[i] >> 4];
    out[2 * i + 1] = digits[p[i] & 15];
  }
  return out;
}
}  // namespace

std::string random_hex(std::size_t bytes) {
  std::vector<unsigned char> buf(bytes);
  if (RAND_bytes(buf.data(), static_cast<int>(bytes)) != 1)
    throw RuntimeError("the system random generator failed");
  return to_hex(buf.data(), bytes);
}

bool constant_time_equal(std::string_view a, std::string_view b) {
  // Compare digests, which have equal length, so that the length of a guess leaks nothing.
  const std::string da = sha256_hex(a), db = sha256_hex(b);
  return CRYPTO_memcmp(da.data(), db.data(), da.size()) == 0;
}

}  // namespace percept::server::crypto
