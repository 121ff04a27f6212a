#include "app/HugePages.h"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace ghostlab::app {

bool setHugePageTunables() {
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables && std::strstr(tunables, "glibc.malloc.hugetlb")) return false;  // set already (or opted out)
  std::string value = "glibc.malloc.hugetlb=1";
  if (!tunables || !std::strstr(tunables, "glibc.malloc.mmap_threshold"))
    value += ":glibc.malloc.mmap_threshold=33554432";  // 32 MiB, glibc's ceiling on 64-bit
  if (tunables && *tunables) value = std::string(tunables) + ":" + value;
  return setenv("GLIBC_TUNABLES", value.c_str(), 1) == 0;
}

void reexecWithHugePages(char** argv) {
  if (!setHugePageTunables()) return;
  execv("/proc/self/exe", argv);
  // Still here: the exec failed (no /proc, say). Run on as we are; a child process of ours
  // would carry the tunable, which is harmless.
}

}  // namespace ghostlab::app
