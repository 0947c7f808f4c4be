// Exposure events and trajectory observations of a project (see
// trajectory_attachment.hpp).
#include "alidade/io/project/trajectory_attachment.hpp"

#include "alidade/io/formats/events_file.hpp"
#include "alidade/io/formats/sbet_file.hpp"
#include "alidade/io/formats/text_trajectory.hpp"
#include "alidade/models/geometry/frames.hpp"
#include "alidade/models/trajectory/trajectory_frame.hpp"
#include "alidade/models/trajectory/trajectory_lookup.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>

namespace alidade::io {

namespace {

// Runs `read` and restates an error of a data file at the record naming it.
template <class Read>
auto at_record(const SourcePosition& where, const std::string& what, Read&& read) {
  try {
    return read();
  } catch (const models::InputError& e) {
    fail(where, what + ": " + e.what());
  }
}

std::unique_ptr<models::Trajectory> open_trajectory(const TrajectoryRecord& record) {
  return at_record(record.where, "trajectory", [&]() -> std::unique_ptr<models::Trajectory> {
    if (record.format == TrajectoryFormat::sbet)
      return std::make_unique<SbetFile>(record.path, record.path);
    return std::make_unique<models::EpochTrajectory>(
        read_text_trajectory(record.path, record.path));
  });
}

int trajectory_mount(const TrajectoryRecord& record, const ParseState& state) {
  if (!record.mount.empty()) {
    const int mount = state.mounts.find(record.mount);
    if (mount < 0) fail(record.where, "trajectory: undeclared mount", record.mount);
    return mount;
  }
  if (state.block.mounts.size() != 1)
    fail(record.where,
         "trajectory: missing key mount=ID (the project has " +
             std::to_string(state.block.mounts.size()) + " mounts)",
         record.path);
  return 0;
}

std::string seconds(double t_s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6f", t_s);
  return text;
}

[[noreturn]] void fail_lookup(const models::Photo& photo, double t_s,
                              const models::TrajectoryLookup& lookup,
                              const models::Trajectory& trajectory, double max_gap_s) {
  std::string message = "photo " + photo.id + " exposed at trajectory time " + seconds(t_s) + " s ";
  if (lookup.status == models::LookupStatus::in_gap) {
    message += "falls in a gap between " + trajectory.describe(lookup.before) + " and " +
               trajectory.describe(lookup.before + 1) + " of " + trajectory.name() + " (" +
               seconds(trajectory.time_s(lookup.before + 1) - trajectory.time_s(lookup.before)) +
               " s, longer than max_gap=" + seconds(max_gap_s) + " s)";
  } else {
    message +=
        std::string(lookup.status == models::LookupStatus::before_span ? "before" : "after") +
        " the span of " + trajectory.name() + ": " + models::describe_span(trajectory);
  }
  fail(SourcePosition{&photo.where.file, photo.where.line}, message, photo.id);
}

// d(frame)/d(N E D) at p: carries per-epoch N E D sigmas into frame axes.
Eigen::Matrix3d frame_wrt_ned(const models::Frame& frame, const Eigen::Vector3d& p_ecef_m) {
  const models::Geodetic g = models::geodetic_from_ecef(p_ecef_m);
  const Eigen::Matrix3d ecef_from_ned = models::ecef_from_ned(g.lat_rad, g.lon_rad);
  Eigen::Matrix3d j;
  for (int i = 0; i < 3; ++i)
    j.col(i) = models::frame_velocity(frame, p_ecef_m, ecef_from_ned.col(i));
  return j;
}

struct Attached {
  int photos = 0;
  int kept_gps = 0;
  int kept_imu = 0;
};

void add_gps(const TrajectoryRecord& record, const models::ExposureState& state, int photo,
             models::Block& block) {
  models::GpsObservation& gps = block.gps.emplace_back();
  gps.photo = photo;
  gps.position_m = models::frame_from_ecef(block.frame, state.p_ecef_m);
  gps.where = record.where.location();
  if (record.sigma_gps_m) {
    gps.sigma_m = *record.sigma_gps_m;
  } else if (state.sigma_ned_m) {
    const Eigen::Matrix3d j = frame_wrt_ned(block.frame, state.p_ecef_m);
    gps.covariance_m2 = j * state.sigma_ned_m->cwiseAbs2().asDiagonal() * j.transpose();
  }
}

void add_imu(const TrajectoryRecord& record, const models::ExposureState& state, int photo,
             models::Block& block) {
  models::ImuObservation& imu = block.imu.emplace_back();
  imu.photo = photo;
  imu.rph_rad = state.rph_rad;
  imu.where = record.where.location();
  if (record.sigma_imu_rad)
    imu.sigma_rad = *record.sigma_imu_rad;
  else if (state.sigma_rph_rad)
    imu.sigma_rad = *state.sigma_rph_rad;
}

std::vector<char> observed_photos(std::size_t photos, const auto& observations) {
  std::vector<char> has(photos, 0);
  for (const auto& observation : observations) has[static_cast<std::size_t>(observation.photo)] = 1;
  return has;
}

Attached attach_one(const TrajectoryRecord& record, ParseState& state) {
  models::Block& block = state.block;
  const int mount = trajectory_mount(record, state);
  const std::unique_ptr<models::Trajectory> trajectory = open_trajectory(record);
  const std::vector<char> has_gps = observed_photos(block.photos.size(), block.gps);
  const std::vector<char> has_imu = observed_photos(block.photos.size(), block.imu);
  Attached attached;
  for (std::size_t p = 0; p < block.photos.size(); ++p) {
    models::Photo& photo = block.photos[p];
    if (photo.mount != mount) continue;
    const double t_s = photo.t_s + record.time_offset_s;
    const models::TrajectoryLookup lookup =
        models::state_at_time(*trajectory, t_s, record.max_gap_s);
    if (lookup.status != models::LookupStatus::inside)
      fail_lookup(photo, t_s, lookup, *trajectory, record.max_gap_s);
    ++attached.photos;
    const int index = static_cast<int>(p);
    if (has_gps[p])
      ++attached.kept_gps;
    else
      add_gps(record, lookup.state, index, block);
    if (has_imu[p])
      ++attached.kept_imu;
    else
      add_imu(record, lookup.state, index, block);
    if (!photo.velocity_m_s)
      photo.velocity_m_s =
          models::frame_velocity(block.frame, lookup.state.p_ecef_m, lookup.state.v_ecef_m_s);
  }
  return attached;
}

void note(const TrajectoryRecord& record, const Attached& attached, models::Block& block) {
  std::string text = "trajectory " + record.path + " (" + *record.where.file + ":" +
                     std::to_string(record.where.line) + "): GPS and IMU of " +
                     std::to_string(attached.photos) + " photos interpolated";
  if (attached.kept_gps + attached.kept_imu > 0)
    text += "; their own records win for " + std::to_string(attached.kept_gps) + " gps and " +
            std::to_string(attached.kept_imu) + " imu";
  block.notes.push_back(std::move(text));
}

}  // namespace

void apply_exposure_events(ParseState& state) {
  std::vector<const EventsRecord*> timed_by(state.block.photos.size(), nullptr);
  for (const EventsRecord& record : state.events) {
    const std::vector<ExposureEvent> events = at_record(
        record.where, "events", [&] { return read_events_file(record.path, record.path); });
    for (const ExposureEvent& event : events) {
      const models::SourceLocation line{record.path, event.line};
      const int photo = state.photos.find(event.photo);
      if (photo < 0)
        fail(record.where,
             "events: " +
                 std::string(models::InputError(line, "undeclared photo", event.photo).what()));
      const EventsRecord*& first = timed_by[static_cast<std::size_t>(photo)];
      if (first)
        fail(
            record.where,
            "events: " + std::string(models::InputError(
                                         line, "photo already timed by " + first->path, event.photo)
                                         .what()));
      first = &record;
      state.block.photos[static_cast<std::size_t>(photo)].t_s = event.t_gps_s;
    }
  }
}

void attach_trajectories(ParseState& state) {
  std::vector<int> mounts;
  for (const TrajectoryRecord& record : state.trajectories) {
    const int mount = trajectory_mount(record, state);
    if (std::find(mounts.begin(), mounts.end(), mount) != mounts.end())
      fail(record.where,
           "trajectory: a second trajectory for mount " +
               state.block.mounts[static_cast<std::size_t>(mount)].id,
           record.path);
    mounts.push_back(mount);
    note(record, attach_one(record, state), state.block);
  }
}

}  // namespace alidade::io
