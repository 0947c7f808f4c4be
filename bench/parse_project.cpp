// Project-parsing benchmark: times io::parse_project on a large project.
//
// Without PROJECT it writes a synthetic block into a temporary directory
// (removed afterwards): 100 strips of 100 photos with GPS and IMU, 1,000,000
// tie points, and IMAGES `image` records (default 5,000,000) in an included
// file, every point on 5 photos, a quarter of the records with sigma=. The
// include stands after the declarations; with --forward it stands first, so
// that every image record names a photo and a point declared later (the
// parser's slower path).
// It then parses the project RUNS times (default 5) on --threads T threads
// (default 1) and prints each wall time and the median. With --build it also
// times models::build_problem on each parsed block (after
// compute_approximations, as `alidade adjust` does): the "problem set-up"
// phase. With --write DIR it only writes the synthetic project into DIR
// (DIR/block.adj and DIR/images.adj), e.g. to time `alidade check`.
//
// Usage: parse_project [--images N] [--runs R] [--forward] [--threads T] [--build]
//                      [--write DIR | PROJECT.adj]
#include "alidade/io/project/project_parser.hpp"
#include "alidade/models/input_error.hpp"
#include "alidade/models/photogrammetry/approximations.hpp"
#include "alidade/models/problem_builder.hpp"

#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

namespace {

constexpr int kStrips = 100;
constexpr int kPhotosPerStrip = 100;
constexpr int kPhotos = kStrips * kPhotosPerStrip;
constexpr int kPoints = 1'000'000;
constexpr int kPhotoStride = 2003;  // photos of a point: (k + j * stride) mod kPhotos, distinct

void write_file(const std::filesystem::path& path, const fmt::memory_buffer& text) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file || std::fwrite(text.data(), 1, text.size(), file) != text.size()) {
    throw std::runtime_error("cannot write " + path.string());
  }
  std::fclose(file);
}

std::filesystem::path write_project(const std::filesystem::path& dir, long images, bool forward) {
  std::mt19937_64 random(42);
  std::uniform_real_distribution<double> coordinate(-110.0, 110.0);
  fmt::memory_buffer main;
  auto out = std::back_inserter(main);
  fmt::format_to(out,
                 "title \"parse_project benchmark\"\n"
                 "frame utm 31N\n"
                 "units length=m image=mm angle=deg\n"
                 "camera dmc c=120.0 x0=0.0 y0=0.0\n"
                 "mount m1 camera=dmc lever=0.1,-0.2,1.5 boresight=0:00:10,-0:00:05,0:01:00\n"
                 "sigma image=3um gps=0.05 imu=0.005\n"
                 "estimate mount.m1.lever mount.m1.boresight sigma.mount.m1.lever=0.1m\n");
  if (forward) fmt::format_to(out, "include images.adj\n");
  for (int s = 0; s < kStrips; ++s) fmt::format_to(out, "strip s{} t0=mean\n", s);
  for (int p = 0; p < kPhotos; ++p) {
    const int s = p / kPhotosPerStrip;
    const double t = 1000.0 + p * 2.5;
    const double x = 400000.0 + (p % kPhotosPerStrip) * 300.0;
    const double y = 4500000.0 + s * 500.0;
    fmt::format_to(out, "photo {} mount=m1 strip=s{} t={:.3f} eo={:.2f},{:.2f},1500,0,0,{}\n",
                   100000 + p, s, t, x, y, s % 2 ? 180 : 0);
    fmt::format_to(out, "gps {} {:.3f} {:.3f} 1501.500 sigma=0.05,0.05,0.10\n", 100000 + p, x, y);
    fmt::format_to(out, "imu {} 0.01 -0.02 {} sigma=0.005deg\n", 100000 + p, s % 2 ? 180 : 0);
  }
  for (int k = 0; k < kPoints; ++k) fmt::format_to(out, "point p{}\n", k);
  for (int k = 0; k < 20; ++k) {
    fmt::format_to(out, "control c{} {:.3f} {:.3f} 250.0 sigma=0.02,0.02,0.03\n", k,
                   400000.0 + k * 1000.0, 4500000.0 + k * 2000.0);
  }
  if (!forward) fmt::format_to(out, "include images.adj\n");
  const std::filesystem::path project = dir / "block.adj";
  write_file(project, main);

  fmt::memory_buffer observations;
  auto obs = std::back_inserter(observations);
  for (long i = 0; i < images; ++i) {
    const long point = i / 5 % kPoints;
    const long photo = (point + (i % 5) * kPhotoStride) % kPhotos;
    fmt::format_to(obs, "image {} p{} {:.6f} {:.6f}{}\n", 100000 + photo, point, coordinate(random),
                   coordinate(random), i % 4 == 0 ? " sigma=0.003" : "");
  }
  write_file(dir / "images.adj", observations);
  return project;
}

// The wall time of build_problem on `block`, after its approximations.
double time_build(alidade::models::Block& block) {
  alidade::models::compute_approximations(block);
  const auto start = std::chrono::steady_clock::now();
  const alidade::models::BlockProblem built = alidade::models::build_problem(block);
  const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
  fmt::print("  problem set-up: {:.3f} s wall ({} observations)\n", took.count(),
             built.problem.observation_count());
  return took.count();
}

}  // namespace

int main(int argc, char** argv) {
  long images = 5'000'000;
  int runs = 5;
  bool forward = false;
  bool build = false;
  int threads = 1;
  std::filesystem::path project;
  std::filesystem::path write_only;
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument == "--images" && i + 1 < argc) {
      images = std::stol(argv[++i]);
    } else if (argument == "--runs" && i + 1 < argc) {
      runs = std::max(1, std::stoi(argv[++i]));
    } else if (argument == "--forward") {
      forward = true;
    } else if (argument == "--threads" && i + 1 < argc) {
      threads = std::max(1, std::stoi(argv[++i]));
    } else if (argument == "--build") {
      build = true;
    } else if (argument == "--write" && i + 1 < argc) {
      write_only = argv[++i];
    } else if (!argument.starts_with("--") && project.empty()) {
      project = argument;
    } else {
      fmt::print(stderr,
                 "usage: {} [--images N] [--runs R] [--forward] [--threads T] [--build] [--write "
                 "DIR | PROJECT.adj]\n",
                 argv[0]);
      return 2;
    }
  }
  if (images < 0 || images > static_cast<long>(kPoints) * 5) {
    fmt::print(stderr, "--images: 0 to {} (each point on 5 photos)\n", kPoints * 5);
    return 2;
  }
  if (!write_only.empty()) {
    std::filesystem::create_directories(write_only);
    fmt::print("wrote {}\n", write_project(write_only, images, forward).string());
    return 0;
  }
  std::filesystem::path temporary;
  if (project.empty()) {
    temporary = std::filesystem::temp_directory_path() /
                fmt::format("alidade-parse-bench-{}", std::random_device{}());
    std::filesystem::create_directories(temporary);
    const auto start = std::chrono::steady_clock::now();
    project = write_project(temporary, images, forward);
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    fmt::print("wrote {} ({} image records) in {:.2f} s\n", project.string(), images, took.count());
  }
  std::vector<double> seconds, cpu_seconds, build_seconds;
  int status = 0;
  try {
    for (int run = 0; run < runs; ++run) {
      const auto start = std::chrono::steady_clock::now();
      const std::clock_t cpu_start = std::clock();
      alidade::models::Block block = alidade::io::parse_project(project, threads);
      const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
      const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
      seconds.push_back(took.count());
      cpu_seconds.push_back(cpu);
      fmt::print(
          "run {}: {:.3f} s wall, {:.3f} s CPU  ({} photos, {} points, {} image, {} gps, {} imu "
          "records)\n",
          run + 1, took.count(), cpu, block.photos.size(), block.points.size(), block.images.size(),
          block.gps.size(), block.imu.size());
      if (build) build_seconds.push_back(time_build(block));
    }
    std::sort(seconds.begin(), seconds.end());
    std::sort(cpu_seconds.begin(), cpu_seconds.end());
    fmt::print("median of {} runs: {:.3f} s wall, {:.3f} s CPU\n", runs,
               seconds[seconds.size() / 2], cpu_seconds[cpu_seconds.size() / 2]);
    if (build) {
      std::sort(build_seconds.begin(), build_seconds.end());
      fmt::print("median problem set-up: {:.3f} s wall\n", build_seconds[build_seconds.size() / 2]);
    }
  } catch (const alidade::models::InputError& error) {
    fmt::print(stderr, "{}\n", error.what());
    status = 1;
  }
  if (!temporary.empty()) std::filesystem::remove_all(temporary);
  return status;
}
