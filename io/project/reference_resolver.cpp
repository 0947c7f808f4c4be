#include "alidade/io/project/reference_resolver.hpp"

#include "alidade/base/huge_pages.hpp"
#include "alidade/models/drift_reference.hpp"

#include <algorithm>
#include <limits>
#include <thread>

namespace alidade::io {

namespace {

// Fewer forward images than this are looked up on one thread.
constexpr std::size_t kForwardImagesPerThread = 65536;

[[noreturn]] void fail_at(const models::SourceLocation& where, const std::string& message,
                          std::string_view token) {
  fail(SourcePosition{&where.file, where.line}, message, token);
}

int lookup(const IdIndex& index, std::string_view id, const char* what,
           const models::SourceLocation& where) {
  const int found = index.find(id);
  if (found < 0) fail_at(where, std::string("undeclared ") + what, id);
  return found;
}

void resolve_mounts(ParseState& state) {
  auto& mounts = state.block.mounts;
  for (std::size_t i = 0; i < mounts.size(); ++i) {
    mounts[i].camera = lookup(state.cameras, state.mount_camera[i], "camera", mounts[i].where);
  }
}

void resolve_photos(ParseState& state) {
  auto& photos = state.block.photos;
  for (std::size_t i = 0; i < photos.size(); ++i) {
    models::Photo& photo = photos[i];
    if (!state.photo_mount[i].empty()) {
      photo.mount = lookup(state.mounts, state.photo_mount[i], "mount", photo.where);
    } else if (state.block.mounts.size() == 1) {
      photo.mount = 0;
    } else {
      fail_at(photo.where,
              "photo: missing key mount=ID (the project has " +
                  std::to_string(state.block.mounts.size()) + " mounts)",
              photo.id);
    }
    if (!state.photo_strip[i].empty()) {
      photo.strip = lookup(state.strips, state.photo_strip[i], "strip", photo.where);
    }
  }
}

// Looks up the forward images [begin, end) that the index resolves; returns
// the first one left unresolved (an undeclared photo or point), or `end`.
// Reads the indexes only, with a photo cache of its own, so that ranges may
// be resolved side by side.
std::size_t look_up_forward_images(ParseState& state, std::size_t begin, std::size_t end) {
  std::string_view last_photo_id;
  int last_photo = -1;
  std::size_t first_unresolved = end;
  for (std::size_t f = begin; f < end; ++f) {
    const ParseState::ForwardImage& forward = state.forward_images[f];
    models::ImageObservation& image = state.block.images[forward.image];
    if (image.photo < 0) {
      if (forward.photo != last_photo_id) {
        last_photo_id = forward.photo;
        last_photo = state.photos.find(forward.photo);
      }
      image.photo = last_photo;
    }
    if (image.point < 0) image.point = state.points.find(forward.point);
    if ((image.photo < 0 || image.point < 0) && first_unresolved == end) first_unresolved = f;
  }
  return first_unresolved;
}

// The forward images looked up in one range per thread; fails at the first
// unresolved one in file order.
void resolve_forward_images(ParseState& state) {
  const std::size_t count = state.forward_images.size();
  const std::size_t ranges =
      count < kForwardImagesPerThread
          ? 1
          : std::max<std::size_t>(1, static_cast<std::size_t>(state.threads));
  std::vector<std::size_t> first(ranges, count);
  {
    std::vector<std::jthread> helpers;
    for (std::size_t r = 1; r < ranges; ++r) {
      helpers.emplace_back([&, r] {
        first[r] = look_up_forward_images(state, count * r / ranges, count * (r + 1) / ranges);
        if (first[r] == count * (r + 1) / ranges) first[r] = count;
      });
    }
    first[0] = look_up_forward_images(state, 0, count / ranges);
    if (first[0] == count / ranges) first[0] = count;
  }
  const std::size_t failed = *std::min_element(first.begin(), first.end());
  if (failed == count) return;
  const ParseState::ForwardImage& forward = state.forward_images[failed];
  const models::ImageObservation& image = state.block.images[forward.image];
  if (image.photo < 0) fail_at(image.where, "undeclared photo", forward.photo);
  fail_at(image.where, "undeclared point", forward.point);
}

void resolve_images(ParseState& state) {
  auto& images = state.block.images;
  resolve_forward_images(state);
  // Point measured twice on one photo: bucket the images by photo (stable),
  // then mark each point with the last photo it was seen on.
  const std::size_t photo_count = state.block.photos.size();
  std::vector<std::size_t> start(photo_count + 1, 0);
  for (const auto& image : images) ++start[static_cast<std::size_t>(image.photo) + 1];
  for (std::size_t p = 0; p < photo_count; ++p) start[p + 1] += start[p];
  std::vector<std::size_t> by_photo;
  base::reserve_advised(by_photo, images.size());
  by_photo.resize(images.size());
  std::vector<std::size_t> next(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < images.size(); ++i) {
    by_photo[next[static_cast<std::size_t>(images[i].photo)]++] = i;
  }
  std::vector<int> seen_on(state.block.points.size(), -1);
  std::vector<std::size_t> first_image(state.block.points.size());
  for (std::size_t k = 0; k < by_photo.size(); ++k) {
    const auto& image = images[by_photo[k]];
    const auto point = static_cast<std::size_t>(image.point);
    if (seen_on[point] == image.photo) {
      const auto& first = images[first_image[point]].where;
      fail_at(image.where,
              "point measured twice on photo " + state.block.photos[image.photo].id +
                  "; first at " + first.file + ":" + std::to_string(first.line),
              state.block.points[point].id);
    }
    seen_on[point] = image.photo;
    first_image[point] = by_photo[k];
  }
}

// Resolves the photo of each gps or imu observation; one per photo.
template <class Observations>
void resolve_per_photo(Observations& observations, const std::vector<std::string_view>& photos,
                       const char* what, ParseState& state) {
  std::vector<int> first(state.block.photos.size(), -1);
  for (std::size_t i = 0; i < observations.size(); ++i) {
    auto& observation = observations[i];
    observation.photo = lookup(state.photos, photos[i], "photo", observation.where);
    int& seen = first[static_cast<std::size_t>(observation.photo)];
    if (seen >= 0) {
      const auto& where = observations[static_cast<std::size_t>(seen)].where;
      fail_at(observation.where,
              std::string("second ") + what + " observation of this photo; the first is at " +
                  where.file + ":" + std::to_string(where.line),
              photos[i]);
    }
    seen = static_cast<int>(i);
  }
}

void check_drift_scopes(const ParseState& state) {
  const auto& block = state.block;
  if (models::drift_scope_lacks_strips(block, block.gps_drift.scope)) {
    fail_at(block.gps_drift.where, "gps_drift scope=strip, but the project has no strips",
            "scope=strip");
  }
  if (models::drift_scope_lacks_strips(block, block.imu_drift.scope)) {
    fail_at(block.imu_drift.where, "imu_drift scope=strip, but the project has no strips",
            "scope=strip");
  }
}

}  // namespace

void resolve_references(ParseState& state) {
  resolve_mounts(state);
  resolve_photos(state);
  resolve_images(state);
  resolve_per_photo(state.block.gps, state.gps_photo, "gps", state);
  resolve_per_photo(state.block.imu, state.imu_photo, "imu", state);
  models::resolve_strip_reference_times(state.block);  // models/drift_reference.hpp
  check_drift_scopes(state);
}

}  // namespace alidade::io
