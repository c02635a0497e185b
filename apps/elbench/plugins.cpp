#include "plugins.hpp"

#include <dlfcn.h>
#include <elf.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "cli_support.hpp"
#include "elbench/experiment/build.hpp"
#include "elbench/plugin.hpp"

namespace elbench::cli {

namespace {

/// What dlopen must not be handed: a FIFO or device (it would block for
/// ever) or an ELF file shorter than its headers say (dlopen maps it, and
/// touching the missing pages is SIGBUS); "" when the file may be loaded.
/// A file that is no ELF at all is left to dlopen, which refuses it.
std::string unloadable(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return "not a regular file";
  const auto size = std::filesystem::file_size(file, ec);
  std::ifstream in(file, std::ios::binary);
  Elf64_Ehdr h{};
  if (!in.read(reinterpret_cast<char*>(&h), sizeof h) || std::memcmp(h.e_ident, ELFMAG, SELFMAG) != 0 ||
      h.e_ident[EI_CLASS] != ELFCLASS64) {
    return "";
  }
  // Whether [offset, offset + count·entry) lies in the file, without the sum
  // wrapping round (a forged header's offsets are near 2^64).
  const auto inside = [&](std::uint64_t offset, std::uint64_t count, std::uint64_t entry) {
    return offset <= size && count * entry <= size - offset;  // count < 2^16, entry < 2^16: no overflow
  };
  if (!inside(h.e_phoff, h.e_phnum, h.e_phentsize) || !inside(h.e_shoff, h.e_shnum, h.e_shentsize)) {
    return "truncated: its headers reach past its " + std::to_string(size) + " bytes";
  }
  for (std::uint16_t i = 0; i < h.e_phnum; ++i) {  // every loaded segment's bytes must be in the file
    Elf64_Phdr p{};
    in.seekg(static_cast<std::streamoff>(h.e_phoff + std::uint64_t{i} * h.e_phentsize));
    if (!in.read(reinterpret_cast<char*>(&p), sizeof p)) return "truncated: a program header cannot be read";
    if (p.p_type == PT_LOAD && !inside(p.p_offset, 1, p.p_filesz)) {
      return "truncated: a segment reaches past its " + std::to_string(size) + " bytes";
    }
  }
  return "";
}

}  // namespace

void load_plugins(const std::vector<std::string>& files) {
  for (const std::string& file : files) {
    const std::string where = "--plugin " + file + ": ";
    if (const std::string why = unloadable(file); !why.empty()) throw UsageError(where + "cannot load it: " + why);
    // RTLD_NOW: an undefined symbol is reported here, not as a crash mid-run.
    // The handle is never closed: the registered parts live in it.
    void* handle = ::dlopen(file.find('/') == std::string::npos ? ("./" + file).c_str() : file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw UsageError(where + "cannot load it: " + ::dlerror());
    const auto* plugin = static_cast<const ElbenchPlugin*>(::dlsym(handle, "elbench_plugin"));
    if (!plugin) {
      throw UsageError(where + "not an elbench plugin: it has no entry point 'elbench_plugin' (write "
                               "ELBENCH_PLUGIN(your_register_function) once in it, elbench/plugin.hpp)");
    }
    // The interface first: only then is the rest of the layout known.
    if (plugin->interface_version != ELBENCH_PLUGIN_INTERFACE) {
      throw UsageError(where + "written for plugin interface " + std::to_string(plugin->interface_version) +
                       ", this elbench has interface " + std::to_string(ELBENCH_PLUGIN_INTERFACE) +
                       ": rebuild it against this elbench");
    }
    const auto same = [](const char* a, const char* b) { return a && std::strcmp(a, b) == 0; };
    const experiment::BuildInfo& build = experiment::this_build();
    if (!same(plugin->built_for, build.version.c_str()) || !same(plugin->built_at, build.commit.c_str()) ||
        !plugin->register_parts) {
      throw UsageError(where + "built for elbench " + (plugin->built_for ? plugin->built_for : "?") + " (git " +
                       (plugin->built_at ? plugin->built_at : "?") + "), this is elbench " + build.version + " (git " +
                       build.commit + "): rebuild it against this elbench");
    }
    try {
      plugin->register_parts();
    } catch (const std::exception& e) {  // a name taken, most likely
      throw UsageError(where + "its registration failed: " + e.what());
    } catch (...) {
      throw UsageError(where + "its registration failed with an exception that is no std::exception");
    }
  }
}

}  // namespace elbench::cli
