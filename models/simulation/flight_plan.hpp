// The simulator's layout (docs/simulation.md, "How a block is made", step 1):
// the strips of every flight with their nominal photo centres, speeds and
// exposure intervals, the terrain, the candidate tie, control and check
// points, and how far from its nadir a photo can see the ground.
#pragma once

#include "alidade/models/block.hpp"
#include "alidade/models/geometry/frames.hpp"
#include "alidade/models/simulation/simulator.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace alidade::models::simulation {

// The scale-dependent sizes and directions of one flight.
struct FlightGeometry {
  double height_m = 0;     // above the mean terrain
  double footprint_m = 0;  // ground side of the format
  double base_m = 0;
  double strip_spacing_m = 0;
  int photos = 0;
  Eigen::Vector2d along, across;  // unit vectors (east, north) of the strips and across them
  double half_along_m = 0, half_across_m = 0;
};

FlightGeometry flight_geometry(const SimulationSpec& spec, const FlightSpec& flight);

// One strip as planned: nominal photo centres, speed and exposure interval.
struct PlannedStrip {
  std::string id;
  double height_m = 0;  // above the mean terrain
  double speed_m_s = 0;
  double interval_s = 0;
  double azimuth_rad = 0;
  std::vector<Eigen::Vector2d> en_m;  // nominal photo centres in the tangent plane, flight order
};

// Every strip of every flight in flight order (parallel strips, then cross strips).
std::vector<PlannedStrip> plan_strips(const SimulationSpec& spec);

// The terrain height at a position of the tangent plane.
double terrain_height_m(const SimulationSpec& spec, const Eigen::Vector2d& en_m);

// A position of the tangent plane at the area centre, at ellipsoidal height h.
Geodetic geodetic_of(const SimulationSpec& spec, const Eigen::Vector2d& en_m, double h_m);

// A ground point that photos may measure (kept when two do).
struct Candidate {
  PointKind kind = PointKind::tie;
  Eigen::Vector2d en_m;
};

// Tie grid over the union of the flights' coverage, control and check points
// inside the first flight's block, in the axes of the first flight.
std::vector<Candidate> plan_points(const SimulationSpec& spec);

// Horizontal distance from the nadir beyond which a photo sees no ground
// point: the steepest ray of the format (its corner, tilted by |omega| +
// |phi| at most) from `clearance_m` above the lowest terrain, with a fifth
// and 50 m to spare for distortion and for the curvature of the tangent
// plane; unbounded for rays within 10 deg of the horizon.
double ground_reach_m(const SimulationSpec& spec, double clearance_m, double tilt_rad);

}  // namespace alidade::models::simulation
