#include "io/FrameSource.h"

#include <algorithm>
#include <new>
#include <stdexcept>

namespace ghostlab::io {

namespace {
void adoptNewRobots(const FrameSource& source, Session& session) {
  const auto& rs = source.robots();
  for (std::size_t i = session.robots.size(); i < rs.size(); ++i) session.robots.push_back(rs[i]);
}
}  // namespace

std::size_t appendAll(FrameSource& source, Session& session, Progress* progress, std::size_t maxPoints) {
  if (session.frames().empty() && session.name.empty()) session.name = source.name();
  if (!session.room) session.room = source.room();
  adoptNewRobots(source, session);
  const std::size_t frameHint = source.frameCountHint();
  if ((frameHint > 0 || source.pointCountHint() > 0)) {
    try {
      session.reserve(session.frames().size() + frameHint, session.pointCount() + source.pointCountHint());
    } catch (const std::bad_alloc&) {
      // A hint larger than this machine can reserve: the arrays grow as the points come.
    } catch (const std::length_error&) {
    }
  }
  std::size_t appended = 0;
  const std::size_t pointsBefore = session.pointCount();
  while (maxPoints == 0 || session.pointCount() - pointsBefore < maxPoints) {
    FrameData data;
    PoseSource how = PoseSource::Filter;
    if (!source.next(data, how)) break;
    adoptNewRobots(source, session);
    session.append(std::move(data), how);
    ++appended;
    if (frameHint > 0)
      reportProgress(progress, std::min(1.0, double(appended) / double(frameHint)));
    else
      reportProgress(progress, 0.0);
  }
  if (source.done()) source.finish(session);
  reportProgress(progress, 1.0);
  return appended;
}

Session readAll(FrameSource& source, Progress* progress) {
  Session s;
  appendAll(source, s, progress);
  return s;
}

}  // namespace ghostlab::io
