#pragma once
// Transparent huge pages for malloc's large blocks, for the whole process.
//
// On this project's machines (a VM with software OpenGL) first touching fresh memory is
// the dearest part of showing a big cloud: page faults, one per 4 KiB, in the session's
// arrays, the scene's colours and index lists, VTK's packed vertex buffers and llvmpipe's
// copies of them. glibc (2.35+) can ask for transparent huge pages on the blocks it maps
// (tunable glibc.malloc.hugetlb=1: madvise(MADV_HUGEPAGE), 2 MiB pages where the kernel
// allows them, the "madvise" THP mode included), which covers the libraries' buffers as
// well as ours. Tunables are read when a process starts, so the tool sets the variable
// and executes itself again, once. Measured on lap-stereo-large (2.3 M points) in the
// window: the frame that shows it 600 -> 310 ms, the scene's set-up 123 -> 37 ms,
// resident memory the same within 1 % (`bench --ui --filter ui/memory`).
namespace ghostlab::app {

/// Re-executes the program with glibc.malloc.hugetlb=1 added to GLIBC_TUNABLES, unless the
/// variable already sets glibc.malloc.hugetlb (whatever its value: GLIBC_TUNABLES=
/// glibc.malloc.hugetlb=0 opts out) or the exec fails (then it returns and the program
/// runs on with ordinary pages).
void reexecWithHugePages(char** argv);

}  // namespace ghostlab::app
