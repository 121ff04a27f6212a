#pragma once
// GHOSTLAB_AVX2_CLONES before a hot loop's function: an AVX2 copy of it beside the default
// one, picked when the program loads (target_clones: an ifunc). Left out under TSan, where
// the ifunc's resolver runs before the sanitizer's runtime is up and kills the process at
// load (every TSan test program segfaulted before main).
#if defined(__SANITIZE_THREAD__)
#define GHOSTLAB_NO_IFUNC 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define GHOSTLAB_NO_IFUNC 1
#endif
#endif

#ifdef GHOSTLAB_NO_IFUNC
#define GHOSTLAB_AVX2_CLONES
#else
#define GHOSTLAB_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#endif
