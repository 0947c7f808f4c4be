#include "alidade/io/project/parameter_components.hpp"

#include <array>

namespace alidade::io {

namespace {

using C = ParameterComponent;

constexpr std::array<C, 1> kLength{{{"", Kind::length}}};
constexpr std::array<C, 1> kImage{{{"", Kind::image}}};
constexpr std::array<C, 1> kAngle{{{"", Kind::angle}}};
constexpr std::array<C, 1> kTime{{{"", Kind::time}}};
constexpr std::array<C, 1> kVelocity{{{"", Kind::velocity}}};
constexpr std::array<C, 1> kAngularRate{{{"", Kind::angular_rate}}};
constexpr std::array<C, 1> kRatio{{{"", Kind::ratio}}};
constexpr std::array<C, 1> kPerImage1{{{"", Kind::per_image_1}}};
constexpr std::array<C, 1> kPerImage2{{{"", Kind::per_image_2}}};
constexpr std::array<C, 1> kPerImage4{{{"", Kind::per_image_4}}};
constexpr std::array<C, 1> kPerImage6{{{"", Kind::per_image_6}}};

constexpr std::array<C, 3> kXyzLength{
    {{".x", Kind::length}, {".y", Kind::length}, {".z", Kind::length}}};
constexpr std::array<C, 3> kPointXyz{
    {{".X", Kind::length}, {".Y", Kind::length}, {".Z", Kind::length}}};
constexpr std::array<C, 3> kXyzVelocity{
    {{".x", Kind::velocity}, {".y", Kind::velocity}, {".z", Kind::velocity}}};
constexpr std::array<C, 3> kXyzAngle{
    {{".x", Kind::angle}, {".y", Kind::angle}, {".z", Kind::angle}}};
constexpr std::array<C, 3> kOpkAngle{
    {{".omega", Kind::angle}, {".phi", Kind::angle}, {".kappa", Kind::angle}}};
constexpr std::array<C, 3> kRphAngle{
    {{".roll", Kind::angle}, {".pitch", Kind::angle}, {".heading", Kind::angle}}};
constexpr std::array<C, 3> kRphRate{{{".roll", Kind::angular_rate},
                                     {".pitch", Kind::angular_rate},
                                     {".heading", Kind::angular_rate}}};
constexpr std::array<C, 6> kPhoto{{{".X", Kind::length},
                                   {".Y", Kind::length},
                                   {".Z", Kind::length},
                                   {".omega", Kind::angle},
                                   {".phi", Kind::angle},
                                   {".kappa", Kind::angle}}};

// `name` is PREFIX ID SUFFIX with a non-empty ID.
bool has_form(std::string_view name, std::string_view prefix, std::string_view suffix) {
  return name.size() > prefix.size() + suffix.size() && name.starts_with(prefix) &&
         name.ends_with(suffix);
}

// A member of a group: PREFIX ID GROUP [.member], e.g. mount.m1.lever[.x].
std::span<const C> group_or_member(std::string_view name, std::string_view prefix,
                                   std::string_view group, std::span<const C> members,
                                   std::span<const C> member) {
  if (has_form(name, prefix, group)) return members;
  for (const C& m : members) {
    if (name.ends_with(m.suffix) &&
        has_form(name.substr(0, name.size() - m.suffix.size()), prefix, group)) {
      return member;
    }
  }
  return {};
}

std::span<const C> camera_components(std::string_view name) {
  struct Leaf {
    std::string_view suffix;
    std::span<const C> components;
  };
  static constexpr std::array<Leaf, 20> leaves{{
      {".c", kImage},      {".x0", kImage},     {".y0", kImage},     {".k1", kPerImage2},
      {".k2", kPerImage4}, {".k3", kPerImage6}, {".p1", kPerImage1}, {".p2", kPerImage1},
      {".b1", kImage},     {".b2", kImage},     {".b3", kImage},     {".b4", kImage},
      {".b5", kImage},     {".b6", kImage},     {".b7", kImage},     {".b8", kImage},
      {".b9", kImage},     {".b10", kImage},    {".b11", kImage},    {".b12", kImage},
  }};
  for (const Leaf& leaf : leaves) {
    if (has_form(name, "camera.", leaf.suffix)) return leaf.components;
  }
  return {};
}

}  // namespace

std::span<const ParameterComponent> parameter_components(std::string_view name) {
  if (name.starts_with("camera.")) return camera_components(name);
  if (name.starts_with("photo.")) {
    for (const C& member : kPhoto) {
      if (has_form(name, "photo.", member.suffix)) {
        return member.kind == Kind::length ? std::span<const C>(kLength) : kAngle;
      }
    }
    return has_form(name, "photo.", "") ? std::span<const C>(kPhoto) : std::span<const C>();
  }
  if (name.starts_with("point.")) {
    for (const C& member : kPointXyz) {
      if (has_form(name, "point.", member.suffix)) return kLength;
    }
    return has_form(name, "point.", "") ? std::span<const C>(kPointXyz) : std::span<const C>();
  }
  if (name.starts_with("mount.")) {
    if (has_form(name, "mount.", ".sync")) return kTime;
    if (auto c = group_or_member(name, "mount.", ".lever", kXyzLength, kLength); !c.empty()) {
      return c;
    }
    return group_or_member(name, "mount.", ".boresight", kOpkAngle, kAngle);
  }
  if (name.starts_with("gps_drift.")) {
    if (auto c = group_or_member(name, "gps_drift.", ".shift", kXyzLength, kLength); !c.empty()) {
      return c;
    }
    return group_or_member(name, "gps_drift.", ".velocity", kXyzVelocity, kVelocity);
  }
  if (name.starts_with("imu_drift.")) {
    if (auto c = group_or_member(name, "imu_drift.", ".offset", kRphAngle, kAngle); !c.empty()) {
      return c;
    }
    return group_or_member(name, "imu_drift.", ".rate", kRphRate, kAngularRate);
  }
  if (name == "datum.scale") return kRatio;
  if (name == "datum.shift") return kXyzLength;
  if (name == "datum.rotation") return kXyzAngle;
  for (const C& member : kXyzLength) {
    if (name.size() == 11 + member.suffix.size() && name.starts_with("datum.shift") &&
        name.ends_with(member.suffix)) {
      return kLength;
    }
    if (name.size() == 14 + member.suffix.size() && name.starts_with("datum.rotation") &&
        name.ends_with(member.suffix)) {
      return kAngle;
    }
  }
  return {};
}

}  // namespace alidade::io
