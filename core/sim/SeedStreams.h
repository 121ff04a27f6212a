#pragma once
// Independent random streams derived from one seed, so a frame's noise depends only on
// (seed, stream, index) and not on which thread made it or in what order.
#include <cstdint>
#include <random>

namespace ghostlab::sim {

/// SplitMix64 finaliser: a well-mixed 64-bit hash.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

enum class Stream : std::uint64_t { Frame = 1, Odometry = 2, Measurement = 3 };

inline std::mt19937_64 makeRng(std::uint64_t seed, Stream stream, std::uint64_t index) {
  return std::mt19937_64(mix64(mix64(seed) ^ mix64((std::uint64_t(stream) << 56) ^ index)));
}

/// A standard normal sample clamped to +-3 (so simulated noise has a hard bound that
/// geometric checks can use).
template <class Rng>
double clampedNormal(Rng& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  const double v = n(rng);
  return v > 3.0 ? 3.0 : (v < -3.0 ? -3.0 : v);
}

}  // namespace ghostlab::sim
