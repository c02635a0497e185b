// Reading a file a command was given or finds in its folder (a journal, a
// cached cell, a shard, a trace, a plant file): refused at once when it is
// no regular file, since a FIFO or a device would be read for ever.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace elbench {

/// What one read may hold: 1 GiB, past any file elbench writes for a study
/// (a sweep's runs.csv at its caps is about 300 MB).
inline constexpr std::uintmax_t kMaxReadBytes = std::uintmax_t{1} << 30;

/// The bytes of `path`. Throws std::runtime_error naming it when it is
/// missing, not a regular file (a FIFO, a device, a folder), larger than
/// `max_bytes`, or cannot be read.
std::string read_regular_file(const std::filesystem::path& path, std::uintmax_t max_bytes = kMaxReadBytes);

}  // namespace elbench
