// Decompression of bzip2 data (one or more concatenated streams), block by
// block on several threads.
//
// A bzip2 stream is the header "BZh" and a level digit '1'..'9', then blocks,
// each starting with the 48-bit magic 0x314159265359 and its 32-bit CRC at
// any bit offset, then the 48-bit end-of-stream magic 0x177245385090 with the
// stream's combined CRC (each block's CRC folded in as
// combined = rotl(combined, 1) ^ block_crc) and zero bits to the next byte.
// The blocks are independent: each one is copied, bit-shifted to a byte
// boundary, into a stream of its own (header, the block, end-of-stream magic
// and the block's CRC as the combined one) that libbz2 decodes on one of the
// threads; the outputs are joined in order. This is how parallel bzip2
// decoders work (pbzip2, lbzip2).
//
// A stream whose layout the scan cannot confirm (a combined CRC that the
// blocks found do not reproduce: a block magic that happens to occur inside
// compressed data, say), or a block that does not decode, is decoded again
// sequentially by libbz2 alone, whose error then names the fault. The output
// is always byte for byte what `bzip2 -d` writes.
#pragma once

#include <cstddef>
#include <span>
#include <string>

namespace alidade::io {

// The decompressed content of `compressed` (bzip2, concatenated streams
// allowed), on `threads` threads (1: libbz2's sequential decoder alone).
// Errors (models::InputError) name `file`: a corrupt or truncated stream.
std::string decompress_bzip2(std::span<const unsigned char> compressed, const std::string& file,
                             int threads);

// True when `data` starts like a bzip2 stream ("BZh").
bool is_bzip2(std::span<const unsigned char> data);

}  // namespace alidade::io
