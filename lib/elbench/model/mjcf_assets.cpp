#include "elbench/model/mjcf_assets.hpp"

#include <filesystem>
#include <set>
#include <tinyxml2.h>

#include "elbench/base/printable.hpp"
#include "elbench/model/parameter_error.hpp"
#include "elbench/model/xml_file.hpp"

namespace elbench::model {
namespace {

namespace fs = std::filesystem;

/// Includes nest a few levels in published models (a scene includes an
/// arm, which may include its parts); a cycle of includes would not end.
constexpr int kMaxIncludeDepth = 8;

struct Scan {
  fs::path folder;  ///< the main file's folder: every path is relative to it (as MuJoCo resolves them)
  std::string meshdir, texturedir;
  std::set<std::string> missing;
  MjcfAssets out;
};

/// `name` as a path inside the model's folder, refused when it leaves it.
fs::path inside(const Scan& s, const std::string& dir, const std::string& name, const std::string& what) {
  const fs::path relative = fs::path(dir) / name;
  const fs::path normal = relative.lexically_normal();
  const auto outside = [&] {
    throw ParameterError("file", what + " '" + printable(relative.string()) +
                                     "' is outside the model's folder; elbench reads only files beside the model "
                                     "(copy it there and name it relatively)");
  };
  if (relative.is_absolute() || normal.empty() || *normal.begin() == "..") outside();
  // A link inside the folder may point out of it: where the path leads counts, not how it is spelt.
  std::error_code ec;
  const fs::path real = fs::weakly_canonical(s.folder / normal, ec), home = fs::weakly_canonical(s.folder, ec);
  const fs::path within = real.lexically_relative(home);
  if (ec || within.empty() || *within.begin() == "..") outside();
  return s.folder / normal;
}

bool exists_as_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

void scan_element(Scan& s, const tinyxml2::XMLElement& e, int depth);

void scan_file(Scan& s, const fs::path& file, int depth) {
  const XmlFile xml = read_xml_file(file.string(), "MJCF");
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.text.data(), xml.text.size()) != tinyxml2::XML_SUCCESS || !doc.RootElement()) {
    throw ParameterError("file", "cannot parse '" + file.string() + "' as XML: " + printable(doc.ErrorStr()));
  }
  if (depth == 0) s.out.root = doc.RootElement()->Name();
  scan_element(s, *doc.RootElement(), depth);
}

void scan_element(Scan& s, const tinyxml2::XMLElement& e, int depth) {
  const std::string name = e.Name();
  if (name == "default") return;  // defaults name no files
  if (name == "compiler") {
    // MuJoCo 2.2: assetdir sets both folders, meshdir and texturedir override it.
    if (const char* a = e.Attribute("assetdir")) s.meshdir = s.texturedir = a;
    if (const char* m = e.Attribute("meshdir")) s.meshdir = m;
    if (const char* t = e.Attribute("texturedir")) s.texturedir = t;
  }
  const char* file = e.Attribute("file");
  if (file && name == "include") {
    if (depth >= kMaxIncludeDepth) {
      throw ParameterError("file", "includes nest deeper than " + std::to_string(kMaxIncludeDepth) +
                                       " files at '" + printable(file) + "': a cycle of includes?");
    }
    const fs::path path = inside(s, "", file, "included file");
    if (!exists_as_file(path)) throw ParameterError("file", "included file '" + printable(file) + "' is missing");
    s.out.included.push_back(path.lexically_relative(s.folder).string());
    scan_file(s, path, depth + 1);
  } else if (file && (name == "mesh" || name == "texture" || name == "hfield" || name == "skin")) {
    const fs::path path = inside(s, name == "mesh" || name == "skin" ? s.meshdir : s.texturedir, file, name + " file");
    if (!exists_as_file(path)) {
      const std::string ext = path.extension().string();
      if (name != "mesh") {
        throw ParameterError("file", name + " file '" + printable(path.lexically_relative(s.folder).string()) +
                                         "' is missing: ship it beside the model, or remove the <" + name +
                                         "> (elbench's dynamics need none)");
      }
      if (ext != ".obj" && ext != ".stl" && ext != ".OBJ" && ext != ".STL") {
        throw ParameterError("file", "mesh file '" + printable(path.lexically_relative(s.folder).string()) +
                                         "' is missing and elbench stands in only for .obj and .stl meshes: ship "
                                         "the mesh beside the model");
      }
      if (s.missing.insert(path.filename().string()).second) s.out.missing_meshes.push_back(path.filename().string());
    }
  }
  for (const tinyxml2::XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) scan_element(s, *c, depth);
}

}  // namespace

MjcfAssets scan_mjcf_assets(const std::string& file) {
  Scan s;
  s.folder = fs::path(file).parent_path();
  if (s.folder.empty()) s.folder = ".";
  scan_file(s, file, 0);
  return s.out;
}

}  // namespace elbench::model
