// Process-wide allocation policy for long adjustments.
//
// glibc maps every allocation above its mmap threshold (at most 32 MiB) on
// its own and unmaps it when freed; the heap below it is trimmed when its
// top grows free. Memory the system takes back is fresh when it is mapped
// again: each page costs a fault and zeroing, and on a virtual machine that
// reports free guest memory to its host (Linux free page reporting) the host
// must back it again. On the 2-core VM of bench/README.md that is about
// 1.3 s per GiB, against 0.04 s per GiB for memory the process still holds.
// A large block frees and maps hundreds of megabytes between parsing, the
// set-up and the first iteration; a small one does the same inside the heap
// at no cost. keep_freed_memory() makes the large one behave like the small
// one: every allocation comes from the heap, and freed memory stays with the
// process for the next allocation: the 8032-photo bench block adjusts in
// 7.0 s instead of 8.5 s. The price is the heap's fragmentation (peak memory
// 10 % higher there, 15 % on the 516-photo block) and memory returned only
// at exit. Called first thing in main() by the executables;
// a library user decides for their own process.
#pragma once

namespace alidade::lsq {

// Returns false where the C library has no such policy (not glibc).
bool keep_freed_memory();

}  // namespace alidade::lsq
