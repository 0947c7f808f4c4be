// Block-parallel bzip2 decompression (see bzip2_decompression.hpp).
#include "alidade/io/formats/bzip2_decompression.hpp"

#include "alidade/models/input_error.hpp"

#include <bzlib.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <optional>
#include <thread>
#include <vector>

namespace alidade::io {
namespace {

using models::InputError;
using Bytes = std::span<const unsigned char>;

constexpr std::uint64_t kBlockMagic = 0x314159265359;
constexpr std::uint64_t kEndMagic = 0x177245385090;
constexpr int kMagicBits = 48;
constexpr int kCrcBits = 32;
constexpr int kHeaderBits = 32;  // "BZh" and the level digit

// `count` (at most 57) bits of `data` from bit `position` on, most
// significant first; zero bits past the end.
std::uint64_t read_bits(Bytes data, std::uint64_t position, int count) {
  const std::size_t first = position / 8;
  std::uint64_t word = 0;
  for (std::size_t k = first; k < first + 8; ++k)
    word = (word << 8) | (k < data.size() ? data[k] : 0);
  return (word << (position % 8)) >> (64 - count);
}

// Appends bits most significant first; the last byte padded with zeros.
class BitWriter {
 public:
  explicit BitWriter(std::vector<unsigned char>& bytes) : bytes_(bytes) {}
  void put(std::uint64_t value, int count) {  // count <= 32
    bits_ = (bits_ << count) | value;
    count_ += count;
    for (; count_ >= 8; count_ -= 8)
      bytes_.push_back(static_cast<unsigned char>(bits_ >> (count_ - 8)));
  }
  void finish() {
    if (count_ > 0) put(0, 8 - count_);
  }

 private:
  std::vector<unsigned char>& bytes_;
  std::uint64_t bits_ = 0;
  int count_ = 0;
};

struct Magic {
  std::uint64_t bit;  // where its 48 bits start
  bool end;           // end of stream (else a block)
};

// Every bit position where one of the two magics starts. Any occurrence
// covers two whole bytes right after its first byte whatever its bit
// offset; a table of those byte pairs (16 of 65536) filters the positions
// checked bit by bit.
std::vector<Magic> find_magics(Bytes data) {
  std::vector<std::uint8_t> candidate(1 << 16, 0);
  for (const std::uint64_t magic : {kBlockMagic, kEndMagic})
    for (int shift = 0; shift < 8; ++shift) candidate[((magic << (8 - shift)) >> 32) & 0xFFFF] = 1;
  std::vector<Magic> found;
  const std::uint64_t bits = 8 * static_cast<std::uint64_t>(data.size());
  for (std::size_t k = 1; k + 1 < data.size(); ++k) {
    if (!candidate[(data[k] << 8) | data[k + 1]]) continue;
    for (int shift = 0; shift < 8; ++shift) {
      const std::uint64_t start = 8 * (k - 1) + shift;
      if (start + kMagicBits > bits) break;
      const std::uint64_t value = read_bits(data, start, kMagicBits);
      if (value == kBlockMagic || value == kEndMagic) found.push_back({start, value == kEndMagic});
    }
  }
  return found;
}

// One block: its bits, the level of its stream and its CRC.
struct Block {
  std::uint64_t begin, end;
  unsigned char level;
  std::uint32_t crc;
};

bool is_header(Bytes data, std::size_t at) {
  return at + 4 <= data.size() && data[at] == 'B' && data[at + 1] == 'Z' && data[at + 2] == 'h' &&
         data[at + 3] >= '1' && data[at + 3] <= '9';
}

// The blocks of every stream, when the magics found give exactly the
// layout of concatenated streams, each stream's combined CRC reproduced by
// its blocks' CRCs; nothing otherwise.
std::optional<std::vector<Block>> lay_out_blocks(Bytes data, const std::vector<Magic>& magics) {
  std::vector<Block> blocks;
  std::size_t next = 0;  // index into magics
  std::size_t at = 0;    // byte where the next stream starts
  while (at < data.size()) {
    if (!is_header(data, at)) return std::nullopt;
    const unsigned char level = data[at + 3];
    std::uint64_t expected = 8 * static_cast<std::uint64_t>(at) + kHeaderBits;
    std::uint32_t combined = 0;
    for (;; ++next) {
      if (next == magics.size() || magics[next].bit != expected) return std::nullopt;
      if (magics[next].end) break;
      if (next + 1 == magics.size()) return std::nullopt;
      const auto crc =
          static_cast<std::uint32_t>(read_bits(data, magics[next].bit + kMagicBits, kCrcBits));
      combined = ((combined << 1) | (combined >> 31)) ^ crc;
      blocks.push_back({magics[next].bit, magics[next + 1].bit, level, crc});
      expected = magics[next + 1].bit;
    }
    const std::uint64_t crc_bit = magics[next].bit + kMagicBits;
    if (crc_bit + kCrcBits > 8 * static_cast<std::uint64_t>(data.size()) ||
        read_bits(data, crc_bit, kCrcBits) != combined)
      return std::nullopt;
    at = (crc_bit + kCrcBits + 7) / 8;
    ++next;
  }
  if (next != magics.size()) return std::nullopt;
  return blocks;
}

// A stream of its own for one block: header, the block's bits, the
// end-of-stream magic and the block's CRC as the combined CRC.
std::vector<unsigned char> block_stream(Bytes data, const Block& block) {
  std::vector<unsigned char> bytes = {'B', 'Z', 'h', block.level};
  bytes.reserve(4 + (block.end - block.begin) / 8 + 16);
  BitWriter writer(bytes);
  for (std::uint64_t bit = block.begin; bit < block.end; bit += 32) {
    const int count = static_cast<int>(std::min<std::uint64_t>(32, block.end - bit));
    writer.put(read_bits(data, bit, count), count);
  }
  writer.put(kEndMagic >> 24, 24);
  writer.put(kEndMagic & 0xFFFFFF, 24);
  writer.put(block.crc, kCrcBits);
  writer.finish();
  return bytes;
}

// Decodes streams from `in` (one, or with `all` every concatenated one) and
// appends their content to `out`. False where the data are corrupt or end
// inside a stream.
bool decode_streams(Bytes in, std::string& out, bool all) {
  std::size_t used = 0;
  do {
    bz_stream s{};
    if (BZ2_bzDecompressInit(&s, 0, 0) != BZ_OK) return false;
    s.next_in = const_cast<char*>(reinterpret_cast<const char*>(in.data() + used));
    s.avail_in = static_cast<unsigned>(in.size() - used);
    int result = BZ_OK;
    while (result == BZ_OK) {
      const std::size_t produced = out.size();
      out.resize(std::max<std::size_t>(2 * produced, produced + (1 << 20)));
      s.next_out = out.data() + produced;
      s.avail_out = static_cast<unsigned>(out.size() - produced);
      result = BZ2_bzDecompress(&s);
      out.resize(out.size() - s.avail_out);
      if (result == BZ_OK && s.avail_in == 0 && s.avail_out > 0)
        break;  // input ended inside the stream
    }
    used = in.size() - s.avail_in;
    BZ2_bzDecompressEnd(&s);
    if (result != BZ_STREAM_END) return false;
  } while (all && used < in.size());
  return true;
}

// The blocks decoded on `threads` threads, joined in order; nothing when a
// block does not decode.
std::optional<std::string> decode_blocks(Bytes data, const std::vector<Block>& blocks,
                                         int threads) {
  std::vector<std::string> parts(blocks.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> ok{true};
  const auto work = [&] {
    for (std::size_t b = next++; b < blocks.size() && ok; b = next++)
      if (!decode_streams(block_stream(data, blocks[b]), parts[b], false)) ok = false;
  };
  std::vector<std::thread> helpers;
  const int n = std::min<int>(threads, static_cast<int>(blocks.size()));
  for (int t = 1; t < n; ++t) helpers.emplace_back(work);
  work();
  for (auto& helper : helpers) helper.join();
  if (!ok) return std::nullopt;
  std::size_t total = 0;
  for (const auto& part : parts) total += part.size();
  std::string text;
  text.reserve(total);
  for (const auto& part : parts) text += part;
  return text;
}

}  // namespace

bool is_bzip2(std::span<const unsigned char> data) {
  return data.size() >= 3 && data[0] == 'B' && data[1] == 'Z' && data[2] == 'h';
}

std::string decompress_bzip2(std::span<const unsigned char> compressed, const std::string& file,
                             int threads) {
  if (threads > 1)
    if (const auto blocks = lay_out_blocks(compressed, find_magics(compressed));
        blocks && blocks->size() > 1)
      if (auto text = decode_blocks(compressed, *blocks, threads)) return std::move(*text);
  std::string text;
  if (!decode_streams(compressed, text, true))
    throw InputError({file, 0}, "corrupt or truncated bzip2 data");
  return text;
}

}  // namespace alidade::io
