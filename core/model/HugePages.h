#pragma once
// Large per-point buffers (a scene's colours, a selection's bits) touched for the first
// time on the UI thread: on this VM a first touch costs about 4.5 ms a MB in 4 KB page
// faults (147 MB of colours for 36.8 M points: 650-680 ms measured), and 20-260 ms in
// 2 MB transparent huge pages, which Debian's kernel gives only to memory advised for
// them (/sys/kernel/mm/transparent_hugepage/enabled is "madvise").
// reserveInHugePages reserves the room first, advises it, and leaves the touching to the
// caller (resize, fill), so the pages it faults in are huge ones where the kernel has them.
#include <cstddef>
#include <vector>

namespace ghostlab {

/// Advises the whole 2 MB pages inside [data, data + bytes) for transparent huge pages
/// (madvise MADV_HUGEPAGE). Does nothing under 4 MB or where the advice is not supported.
void adviseHugePages(const void* data, std::size_t bytes);

/// Reserves room for `n` elements (a reallocation if there is less) and advises it for
/// huge pages; the contents and size are kept.
template <class T>
void reserveInHugePages(std::vector<T>& v, std::size_t n) {
  if (v.capacity() >= n) return;
  v.reserve(n);
  adviseHugePages(v.data(), v.capacity() * sizeof(T));
}

}  // namespace ghostlab
