// Block-parallel bzip2 decompression against the bzip2 tool: data compressed
// by `bzip2` come back byte for byte on 1, 2 and 3 threads, with many
// blocks, concatenated streams, one block and none; truncated and corrupted
// data are errors on every thread count.
#include "alidade/io/formats/bzip2_decompression.hpp"
#include "alidade/models/input_error.hpp"
#include "io/formats/scratch_directory.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

namespace {

using alidade::io::decompress_bzip2;
using alidade::models::InputError;
using alidade::testing::ScratchDirectory;
using Bytes = std::vector<unsigned char>;

// Lines of numbers like a BAL file's, `lines` of them.
std::string numeric_text(int lines, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> value(-1e3, 1e3);
  std::string text;
  for (int k = 0; k < lines; ++k)
    text += std::to_string(k % 97) + " " + std::to_string(k) + "     " +
            std::to_string(value(random)) + " " + std::to_string(value(random)) + "\n";
  return text;
}

// `text` compressed by the bzip2 tool at `level` (block size level x 100 kB).
Bytes compressed_by_tool(const std::string& text, int level, const ScratchDirectory& dir) {
  const auto plain = dir.path() / "plain.txt";
  std::ofstream(plain, std::ios::binary) << text;
  const std::string command = "bzip2 -f -" + std::to_string(level) + " '" + plain.string() + "'";
  INFO(
      "the bzip2 tool (Debian package bzip2, installed by tools/setup --tests) compresses the "
      "input");
  REQUIRE(std::system(command.c_str()) == 0);
  std::ifstream in(dir.path() / "plain.txt.bz2", std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), {});
}

void check_round_trip(const Bytes& compressed, const std::string& text) {
  for (const int threads : {1, 2, 3}) {
    INFO("threads " << threads);
    const std::string out = decompress_bzip2(compressed, "test.bz2", threads);
    REQUIRE(out.size() == text.size());
    CHECK(out == text);
  }
}

}  // namespace

TEST_CASE("bzip2: many blocks on several threads give the bzip2 tool's input back", "[io][bzip2]") {
  ScratchDirectory dir("alidade-bzip2");
  const std::string text = numeric_text(60000, 1);  // about 2.6 MB: 26 blocks at level 1
  const Bytes compressed = compressed_by_tool(text, 1, dir);
  check_round_trip(compressed, text);
}

TEST_CASE("bzip2: concatenated streams, one block and no block", "[io][bzip2]") {
  ScratchDirectory dir("alidade-bzip2");
  const std::string first = numeric_text(9000, 2), second = numeric_text(7000, 3);
  Bytes both = compressed_by_tool(first, 1, dir);
  const Bytes tail = compressed_by_tool(second, 2, dir);
  both.insert(both.end(), tail.begin(), tail.end());
  check_round_trip(both, first + second);
  check_round_trip(compressed_by_tool("12 3 0.5 -0.25\n", 9, dir), "12 3 0.5 -0.25\n");
  check_round_trip(compressed_by_tool("", 9, dir), "");
}

TEST_CASE("bzip2: truncated or corrupted data are errors on every thread count", "[io][bzip2]") {
  ScratchDirectory dir("alidade-bzip2");
  const Bytes compressed = compressed_by_tool(numeric_text(30000, 4), 1, dir);
  Bytes truncated(compressed.begin(), compressed.end() - 100);
  Bytes corrupted = compressed;
  corrupted[corrupted.size() / 2] ^= 0x10;
  Bytes trailing = compressed;
  trailing.push_back('x');
  for (const int threads : {1, 2}) {
    INFO("threads " << threads);
    CHECK_THROWS_AS(decompress_bzip2(truncated, "test.bz2", threads), InputError);
    CHECK_THROWS_AS(decompress_bzip2(corrupted, "test.bz2", threads), InputError);
    CHECK_THROWS_AS(decompress_bzip2(trailing, "test.bz2", threads), InputError);
  }
}
