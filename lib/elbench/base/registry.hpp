// An open table of named parts (plants, controllers, integration schemes):
// the library registers its own, and code outside it can add more.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace elbench {

/// Entries with a unique `name`, kept in registration order (the order
/// --help lists them). Register before any run starts: the table is not
/// guarded for writers running beside readers.
template <class Entry>
class Registry {
 public:
  /// Adds `entry`; throws std::invalid_argument when its name is taken.
  void add(Entry entry) {
    if (find(entry.name)) throw std::invalid_argument("'" + entry.name + "' is registered already");
    entries_.push_back(std::move(entry));
  }

  /// The entry called `name`, or nullptr.
  const Entry* find(const std::string& name) const {
    for (const Entry& e : entries_) {
      if (e.name == name) return &e;
    }
    return nullptr;
  }

  /// Every name, comma-separated, for messages and --help.
  std::string names() const {
    std::string out;
    for (const Entry& e : entries_) out += (out.empty() ? "" : ", ") + e.name;
    return out;
  }

  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::vector<Entry> entries_;
};

}  // namespace elbench
