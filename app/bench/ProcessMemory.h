#pragma once
// This process's memory, for the benchmarks' memory rows: resident and proportional set
// sizes split into anonymous memory (the heap, mmapped buffers: what the process owns) and
// file-backed pages (shared libraries: shared with every process mapping them, so PSS
// counts only this process's share), from /proc/self/smaps_rollup; and glibc malloc's
// view (bytes in use, bytes held free in the arenas) from mallinfo2.
#include <cstddef>

namespace ghostlab::bench {

struct ProcessMemory {
  std::size_t rss = 0, pss = 0;           // bytes, whole process
  std::size_t anonymous = 0;              // anonymous resident bytes (heap, mmaps)
  std::size_t fileRss = 0, filePss = 0;   // file-backed resident bytes (libraries), and their share
  std::size_t mallocInUse = 0;            // bytes handed out by malloc (mallinfo2 uordblks + hblkhd)
  std::size_t mallocFree = 0;             // bytes malloc holds but has not handed out (fordblks)
};

/// Reads the figures now (zeros where /proc is unavailable).
ProcessMemory processMemory();

/// Returns the free memory of malloc's arenas to the system (malloc_trim(0)).
void trimMalloc();

}  // namespace ghostlab::bench
