#include "plugins.hpp"

#include <dlfcn.h>

#include <cstring>
#include <stdexcept>

#include "cli_support.hpp"
#include "elbench/plugin.hpp"

namespace elbench::cli {

void load_plugins(const std::vector<std::string>& files) {
  for (const std::string& file : files) {
    const std::string where = "--plugin " + file + ": ";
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
    if (!same(plugin->built_for, kVersion) || !same(plugin->built_at, kGitCommit) || !plugin->register_parts) {
      throw UsageError(where + "built for elbench " + (plugin->built_for ? plugin->built_for : "?") + " (git " +
                       (plugin->built_at ? plugin->built_at : "?") + "), this is elbench " + kVersion + " (git " +
                       kGitCommit + "): rebuild it against this elbench");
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
