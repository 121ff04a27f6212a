#include "app/bench/ProcessMemory.h"

#include <malloc.h>

#include <cstdio>
#include <cstring>

namespace ghostlab::bench {

ProcessMemory processMemory() {
  ProcessMemory m;
  if (std::FILE* f = std::fopen("/proc/self/smaps_rollup", "r")) {
    char line[256];
    std::size_t anonPss = 0;
    while (std::fgets(line, sizeof line, f)) {
      unsigned long kb = 0;
      char key[64];
      if (std::sscanf(line, "%63[^:]: %lu kB", key, &kb) != 2) continue;
      const std::size_t bytes = std::size_t(kb) * 1024;
      if (!std::strcmp(key, "Rss")) m.rss = bytes;
      else if (!std::strcmp(key, "Pss")) m.pss = bytes;
      else if (!std::strcmp(key, "Anonymous")) m.anonymous = bytes;
      else if (!std::strcmp(key, "Pss_Anon")) anonPss = bytes;
    }
    std::fclose(f);
    m.fileRss = m.rss > m.anonymous ? m.rss - m.anonymous : 0;
    m.filePss = m.pss > anonPss ? m.pss - anonPss : 0;
  }
  const struct mallinfo2 mi = mallinfo2();
  m.mallocInUse = mi.uordblks + mi.hblkhd;
  m.mallocFree = mi.fordblks;
  return m;
}

void trimMalloc() { malloc_trim(0); }

}  // namespace ghostlab::bench
