#pragma once
// A live source the test feeds: the frames it has made ready are handed out in order, the
// robots it has announced are known, and it never ends (more may come), as a live robot
// team's source behaves between messages.
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "io/FrameSource.h"

namespace ghostlab::ui::livetest {

class QueuedLiveSource : public io::FrameSource {
 public:
  std::string name() const override { return "queued-live"; }
  const std::vector<Robot>& robots() const override { return robots_; }
  bool done() const override { return false; }  // live: more may come
  bool next(FrameData& out, PoseSource& how) override {
    if (ready_.empty()) return false;
    out = std::move(ready_.front());
    ready_.pop_front();
    how = PoseSource::AsGiven;
    return true;
  }

 protected:
  std::vector<Robot> robots_;
  std::deque<FrameData> ready_;
};

}  // namespace ghostlab::ui::livetest
