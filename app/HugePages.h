#pragma once
// Transparent huge pages for malloc's large blocks, for the whole process.
//
// On this project's machines (a VM with software OpenGL) first touching fresh memory is
// the dearest part of showing a big cloud: page faults, one per 4 KiB, in the session's
// arrays, the scene's colours and index lists, VTK's packed vertex buffers and llvmpipe's
// copies of them. glibc (2.35+) can ask for transparent huge pages on its memory
// (tunable glibc.malloc.hugetlb=1: madvise(MADV_HUGEPAGE), 2 MiB pages where the kernel
// allows them, the "madvise" THP mode included), which covers the libraries' buffers as
// well as ours. Measured on lap-stereo-large (2.3 M points) in the window: the frame that
// shows it 600 -> 310 ms, the scene's set-up 123 -> 37 ms, resident memory the same
// within 1 % (`bench --ui --filter ui/memory`).
//
// A block of 128 KiB to a few MiB, though, glibc maps on its own at first, and such a
// mapping gets huge pages only in the 2 MiB-aligned stretches inside it: llvmpipe's
// textures for VTK's framebuffers (4 MiB each at 1280x800) were faulted in 4 KiB at a
// time, 45-65 ms of the application's first frame. So the mmap threshold is set to its
// ceiling too (glibc.malloc.mmap_threshold=32 MiB, what glibc's own dynamic threshold
// reaches after freeing such blocks): blocks below it come from malloc's heaps, which are
// advised as a whole. Measured: VTK's framebuffer set-up 45 -> 2.5 ms; resident memory
// with lap-stereo-large shown 161.8 -> 162.2 B/point.
//
// Tunables are read when a process starts, so the variable must be set before the program
// starts: `ghostlab` (app/launcher/) sets it and runs ghostlab-main, and a program run
// directly (ghostlab-main, ghostlab-bench) sets it and executes itself again, once.
namespace ghostlab::app {

/// Adds glibc.malloc.hugetlb=1 (and glibc.malloc.mmap_threshold at 32 MiB, unless set) to
/// GLIBC_TUNABLES for the programs this process runs; false if the variable sets
/// glibc.malloc.hugetlb already (whatever its value: GLIBC_TUNABLES=glibc.malloc.hugetlb=0
/// opts out) or cannot be set.
bool setHugePageTunables();

/// Re-executes the program with the tunables above, if setHugePageTunables() added them
/// and unless the exec fails (then it returns and the program runs on as it is).
void reexecWithHugePages(char** argv);

}  // namespace ghostlab::app
