// The files an MJCF model names besides itself (<include> and the assets'
// `file`), found before MuJoCo reads it: MuJoCo 2.2 fails the whole load on
// one missing mesh, though the dynamics need none of them (the bodies'
// inertias come from their <inertial>), and it follows any path it is given.
#pragma once

#include <string>
#include <vector>

namespace elbench::model {

struct MjcfAssets {
  std::string root;  ///< the main file's root element ("mujoco" for MJCF)
  /// Mesh files the model names and its folder does not hold, by the name
  /// MuJoCo's virtual file system looks them up by (the file name, no folder).
  std::vector<std::string> missing_meshes;
  /// Every file it includes, as read (relative to the model's folder), in reading order.
  std::vector<std::string> included;
};

/// Scans `file` and the files it includes. Throws ParameterError("file")
/// for a file, included or named as an asset, whose path leaves the model's
/// folder (absolute, or through ".."), for an included file that is missing
/// or not safe to parse (model/xml_file.hpp), for any missing asset but a
/// mesh (a texture, a height field, a skin: each named, with the remedy),
/// and for a missing mesh MuJoCo could not stand in for (not .obj or .stl).
MjcfAssets scan_mjcf_assets(const std::string& file);

}  // namespace elbench::model
