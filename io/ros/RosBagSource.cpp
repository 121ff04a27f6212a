#include "io/ros/RosBagSource.h"

#include "io/ros/RosBagLog.h"

namespace ghostlab::io {

RosBagSource::RosBagSource(const std::string& path, const RosConfig& config)
    : RosBagSource(path, RecordedLogOptions{config, 0.0}) {}

RosBagSource::RosBagSource(const std::string& path, RecordedLogOptions options)
    : RecordedLogSource(std::make_unique<RosBagLog>(path), std::move(options)) {}

}  // namespace ghostlab::io
