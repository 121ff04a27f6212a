// The KTH DynamicMap layout: a scan's PCD (its VIEWPOINT is the sensor pose) and, after a
// "\n#robot_ids.txt\n" line in the input, the optional robot_ids.txt beside pcd/.
#include "io/KthLayout.h"
#include "core/model/Session.h"
#include "tests/fuzz/FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  const auto [scan, ids] = ghostlab::fuzz::splitAt(data, size, "\n#robot_ids.txt\n");
  const fs::path dir = ghostlab::fuzz::scratchDir() / "kth";
  std::error_code ec;
  fs::remove_all(dir, ec);
  ghostlab::fuzz::writeInput("kth/pcd/000000.pcd", reinterpret_cast<const std::uint8_t*>(scan.data()), scan.size());
  if (!ids.empty())
    ghostlab::fuzz::writeInput("kth/robot_ids.txt", reinterpret_cast<const std::uint8_t*>(ids.data()), ids.size());
  return ghostlab::fuzz::readOrRefuse([&] {
    ghostlab::io::KthReader reader(dir);
    ghostlab::Session session;
    ghostlab::FrameData frame;
    ghostlab::PoseSource how;
    while (reader.next(frame, how)) {}
    reader.finish(session);
  });
}
