// What a result depends on of a plant's description file: its bytes, and
// for an MJCF model the bytes of every file it includes, since MuJoCo reads
// them too (a cached cell must not outlive an edit of an included file).
#pragma once

#include <string>

namespace elbench::model {

/// The file's bytes; for an MJCF file (root <mujoco>), followed by each
/// included file's path and bytes, in the order the model reads them.
/// Throws what base/read_file and the MJCF scan throw for a file they refuse.
std::string description_bytes(const std::string& file);

}  // namespace elbench::model
