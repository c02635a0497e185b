// A plugin: a shared library that adds controllers (or plants, schemes) to
// elbench at run time, `elbench run FILE --plugin libmine.so`. It includes
// this header and, once, names the function that registers its parts:
//
//   void register_mine() { elbench::control::controller_types().add(...); }
//   ELBENCH_PLUGIN(register_mine)
//
// which defines the one entry point elbench looks up, carrying the plugin
// interface and the elbench version and commit the plugin was built
// against; elbench refuses a plugin built for another (C++ classes have no
// stable ABI, and between releases every commit carries one version). Link it against elbench::plugin_api (headers only): the
// registries and what a part calls resolve to the elbench that loads it.
#pragma once

#include "elbench/version.hpp"

/// The plugin interface: the entry point's name and layout. Bumped when
/// they change.
#define ELBENCH_PLUGIN_INTERFACE 1

#ifndef ELBENCH_PLUGIN_BUILT_FOR
/// The elbench version a plugin is built against (its headers' version).
#define ELBENCH_PLUGIN_BUILT_FOR ::elbench::kVersion
#endif
#ifndef ELBENCH_PLUGIN_BUILT_AT
/// The commit of those headers.
#define ELBENCH_PLUGIN_BUILT_AT ::elbench::kGitCommit
#endif

extern "C" {
/// What a plugin exports, under the symbol name `elbench_plugin`.
struct ElbenchPlugin {
  int interface_version;   ///< ELBENCH_PLUGIN_INTERFACE when it was built
  const char* built_for;   ///< the elbench version of its headers, e.g. "0.2.0"
  const char* built_at;    ///< their commit, e.g. "55fafad1c2e0"
  void (*register_parts)();  ///< adds its controllers, plants, schemes to the registries
};
}

/// Defines the plugin's entry point; `register_fn` is a `void()` function.
#define ELBENCH_PLUGIN(register_fn)                                                  \
  extern "C" __attribute__((visibility("default"))) const ElbenchPlugin elbench_plugin = { \
      ELBENCH_PLUGIN_INTERFACE, ELBENCH_PLUGIN_BUILT_FOR, ELBENCH_PLUGIN_BUILT_AT, register_fn};
