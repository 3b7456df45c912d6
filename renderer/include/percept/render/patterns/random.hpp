#pragma once
// Deterministic, platform-independent randomness for the pattern sources. The standard
// library's distributions are implementation-defined, so the same seed would give other
// textures on another compiler; everything here is specified to the bit.
#include <cstdint>
#include <initializer_list>

namespace percept::render::patterns {

// SplitMix64 finaliser: a good 64-bit mix, used to derive seeds from (seed, index, ...).
std::uint64_t mix64(std::uint64_t x);
std::uint64_t hash_combine(std::initializer_list<std::uint64_t> values);

// PCG32 (O'Neill, XSH-RR): small state, good statistics, exact reproducibility.
class Rng {
 public:
  explicit Rng(std::uint64_t seed, std::uint64_t stream = 0);
  std::uint32_t next_u32();
  double uniform();                      // [0, 1), 53 random bits
  double uniform(double lo, double hi);  // [lo, hi)
  int below(int n);                      // [0, n), n > 0
  // Poisson-distributed count with the given mean (Knuth's product method, in chunks of mean
  // <= 64 so that exp(-mean) never underflows; a sum of Poisson draws is Poisson).
  int poisson(double mean);
  double normal();  // standard normal (Box-Muller)

 private:
  std::uint64_t state_;
  std::uint64_t inc_;
};

}  // namespace percept::render::patterns
