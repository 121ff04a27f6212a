// ghostlab: the program users run. It turns malloc's huge pages on (app/HugePages.h) and
// runs ghostlab-main, built beside it, with the same arguments, in the same process (an
// exec: same pid, signals and exit code).
//
// Why a launcher: glibc reads its tunables when a process starts, so a program that sets
// them for itself has to start twice, and ghostlab-main loads about 145 libraries (VTK,
// PCL's I/O, ROS, Mesa): 150-180 ms of dynamic linking each start. This program needs only
// the C and C++ runtimes and starts in about a millisecond, so every command, the GUI
// included, starts once. To debug or profile, run ghostlab-main itself (it then executes
// itself again once, with the tunables set).
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "app/HugePages.h"

int main(int, char** argv) {
  ghostlab::app::setHugePageTunables();
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) {
    std::fprintf(stderr, "ghostlab: cannot find this program's folder (/proc/self/exe: %s)\n", std::strerror(errno));
    return 1;
  }
  std::string path(self, std::size_t(n));
  path = path.substr(0, path.rfind('/') + 1) + "ghostlab-main";
  execv(path.c_str(), argv);
  std::fprintf(stderr, "ghostlab: cannot run %s: %s (it is built beside this program: cmake --build BUILD)\n",
               path.c_str(), std::strerror(errno));
  return 1;
}
