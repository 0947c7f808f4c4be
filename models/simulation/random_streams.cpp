// Random streams and hashed image noise (see random_streams.hpp).
#include "alidade/models/simulation/random_streams.hpp"

#include <cmath>
#include <numbers>

namespace alidade::models::simulation {
namespace {

// SplitMix64's finaliser: a bijection of 64-bit words with full avalanche.
std::uint64_t mix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

Eigen::Vector2d image_pair_normal(std::uint32_t seed, std::size_t photo, std::size_t candidate) {
  const std::uint64_t key = mix64(
      mix64(mix64((std::uint64_t{seed} << 32) | std::uint32_t(Stream::image)) ^ photo) ^ candidate);
  const std::uint64_t other = mix64(key);
  constexpr double kUnit = 1.0 / 9007199254740992.0;  // 2^-53
  const double u1 = ((key >> 11) + 0.5) * kUnit;      // in (0, 1): log(u1) is finite
  const double u2 = (other >> 11) * kUnit;
  const double radius = std::sqrt(-2 * std::log(u1));
  return {radius * std::cos(2 * std::numbers::pi * u2),
          radius * std::sin(2 * std::numbers::pi * u2)};
}

}  // namespace alidade::models::simulation
