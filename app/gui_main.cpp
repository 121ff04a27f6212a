// The default action: the GUI on a session (or the demo team); with no display or no UI
// build, the headless demo report.
#include <cstdio>
#include <string>

#include "app/CommandRegistry.h"

namespace ghostlab::app {

int runDefault(const std::string& path, int, char**) {
  std::fprintf(stderr, "ghostlab: the GUI is not built yet (path '%s')\n", path.c_str());
  return kFailure;
}

}  // namespace ghostlab::app
