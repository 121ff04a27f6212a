#pragma once
// The check of a ROS 1 bag's records that RosBagLog runs before rosbag_storage opens it.
// rosbag allocates and copies what a record or field claims, and reads where an index or
// position says, without checking either against the file: a damaged bag would crash it
// (each case a fuzz finding, tests/fuzz/regressions/ros_bag).
#include <string>

namespace ghostlab::io {

/// Walks the bag at `path` (version 2.0; any other version, or a file that cannot be
/// opened, is left for rosbag's open to refuse) and throws std::runtime_error
/// "<path>: not a readable ROS bag (<what>, at byte <n>)" on the first thing rosbag's open
/// or its message reads would take on trust and get wrong:
/// - a record, header, field or connection header claiming more bytes than hold it;
/// - a compressed chunk (lz4, bz2) whose data does not decompress to the size its header
///   gives (decompressed as rosbag does, in memory that grows with what the data yields);
/// - an index entry anywhere but where one of its chunk's records begins;
/// - the bag header's index position or a chunk info's chunk position anywhere but where
///   such a record begins.
void checkBagRecords(const std::string& path);

}  // namespace ghostlab::io
