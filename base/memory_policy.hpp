// Process-wide allocation policy for long adjustments.
//
// glibc maps every allocation above its mmap threshold (at most 32 MiB) on
// its own and unmaps it when freed; the heap below it is trimmed when its
// top grows free. Memory the system takes back is fresh when it is mapped
// again: each page costs a fault and zeroing, and on a virtual machine that
// reports free guest memory to its host (Linux free page reporting) the host
// must back it again, which costs far more per GiB than touching memory the
// process still holds (bench/README.md measures both). A large problem frees
// and maps hundreds of megabytes between parsing, the set-up and the first
// iteration; a small one does the same inside the heap at no cost.
// keep_freed_memory() makes the large one behave like the small one: every
// allocation comes from the heap, and freed memory stays with the process
// for the next allocation, which shortens large adjustments (bench/README.md).
// The price is the heap's fragmentation (a higher peak memory) and memory
// returned only at exit. Called first thing in main() by the executables;
// a library user decides for their own process.
#pragma once

namespace alidade::base {

// Returns false where the C library has no such policy (not glibc).
bool keep_freed_memory();

}  // namespace alidade::base
