// Per-thread direct-mapped cache of rotations; see rotation_cache.hpp.
#include "alidade/models/geometry/rotation_cache.hpp"

#include <array>
#include <cstdint>
#include <cstring>

namespace alidade::models {
namespace {

class RotationCache {
 public:
  const RotationAndDerivatives& get(const double* opk_rad) {
    // Parameter blocks are contiguous, so consecutive photos fall in
    // consecutive slots (the address divided by a photo block's 48 bytes).
    Entry& entry = entries_[(reinterpret_cast<std::uintptr_t>(opk_rad) / 48) % kEntries];
    if (!entry.filled || std::memcmp(entry.angles_rad, opk_rad, sizeof entry.angles_rad) != 0) {
      std::memcpy(entry.angles_rad, opk_rad, sizeof entry.angles_rad);
      entry.rotation =
          rotation_opk_and_derivatives(Eigen::Vector3d(opk_rad[0], opk_rad[1], opk_rad[2]));
      entry.filled = true;
    }
    return entry.rotation;
  }

 private:
  static constexpr std::size_t kEntries = 512;
  struct Entry {
    bool filled = false;
    double angles_rad[3];
    RotationAndDerivatives rotation;
  };
  std::array<Entry, kEntries> entries_{};
};

}  // namespace

const RotationAndDerivatives& cached_rotation_opk_and_derivatives(const double* opk_rad) {
  thread_local RotationCache cache;
  return cache.get(opk_rad);
}

}  // namespace alidade::models
