#include "elbench/io/atomic_output.hpp"

#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace elbench::io {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void fail(const std::string& what, int error) {
  throw WriteError(what + ": " + std::strerror(error));
}

/// A command's folder holds .elbench-COMMAND (run --csv's has .elbench-traces).
const std::string kMarkerPrefix = ".elbench-";

/// What an earlier elbench's folder of `command` holds beside its
/// summary.json (it wrote no marker): such a folder is the command's own.
const char* own_file_of(const std::string& command) {
  if (command == "sweep") return "meta.json";
  if (command == "tune") return "tuned_sets.txt";
  if (command == "suite") return "cells";
  return nullptr;
}

/// Refuses an existing --out folder of another command's, or one whose
/// summary.json `command` did not write (a user's).
void check_folder_owner(const fs::path& target, const fs::path& path, const std::string& command) {
  std::error_code ec;
  const std::string own = kMarkerPrefix + command;
  if (fs::is_regular_file(target / own, ec)) return;  // its own: resumed
  for (const auto& entry : fs::directory_iterator(target, ec)) {
    const std::string name = entry.path().filename().string();
    // Its own marker may appear while the folder is scanned: shards of one
    // sweep (a Slurm array) start into one folder at once.
    if (name.rfind(kMarkerPrefix, 0) == 0 && name != own) {
      const std::string other = name == kMarkerPrefix + "traces" ? "run --csv" : name.substr(kMarkerPrefix.size());
      throw WriteError("cannot write " + path.string() + ": it holds the results of elbench " + other + " (" + name +
                       "), not of elbench " + command +
                       "; name a new or empty folder");
    }
  }
  const char* legacy = own_file_of(command);
  if (fs::exists(target / "summary.json", ec) && !(legacy && fs::exists(target / legacy, ec))) {
    throw WriteError("cannot write " + path.string() + ": it holds a summary.json that elbench " + command +
                     " did not write here (no " + kMarkerPrefix + command + "); name a new or empty folder");
  }
}

/// The folder a path lives in ("." for a bare file name).
fs::path folder_of(const fs::path& path) {
  const fs::path parent = path.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

/// Flushes a file or folder to the disk (its data, or its entries). Some
/// file systems cannot fsync a folder (EINVAL, ENOTSUP): nothing to do there.
void sync(const fs::path& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    fail("cannot open " + path.string(), error);
  }
  const int rc = ::fsync(fd);
  const int error = errno;
  ::close(fd);
  const bool folder = (flags & O_DIRECTORY) != 0;
  if (rc != 0 && !(folder && (error == EINVAL || error == ENOTSUP))) fail("cannot flush " + path.string(), error);
}

void check_folder_writable(const fs::path& folder, const fs::path& for_path) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw WriteError("cannot write " + for_path.string() + ": no folder " + folder.string());
  if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    const int error = errno;
    fail("cannot write " + for_path.string(), error);
  }
}

std::string host_name() {
  char host[256] = "host";
  ::gethostname(host, sizeof host - 1);
  host[sizeof host - 1] = '\0';
  return host;
}

/// "HOST-PID": staging names that differ between runs on hosts sharing a disk.
std::string run_tag() { return host_name() + "-" + std::to_string(::getpid()); }

/// Removes what killed runs on this host left in `folder`: entries named
/// PREFIX + PID (+ "-" + anything), PREFIX ending in "HOST-", whose process
/// is gone. A live run's (or another host's) are left alone.
void remove_dead_leftovers(const fs::path& folder, const std::string& prefix) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const std::string pid = rest.substr(0, rest.find('-'));
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos || pid.size() > 9) continue;
    if (::kill(static_cast<pid_t>(std::stol(pid)), 0) != 0 && errno == ESRCH) fs::remove_all(entry.path(), ec);
  }
}

}  // namespace

void write_file_atomically(const fs::path& path, const std::string& text) {
  // mkstemp: a name no other writer (thread, process, host) has; the host
  // and pid in it let a later run remove what a killed one left.
  const std::string prefix = "." + path.filename().string() + ".tmp-" + host_name() + "-";
  remove_dead_leftovers(folder_of(path), prefix);
  std::string name = (folder_of(path) / (prefix + std::to_string(::getpid()) + "-XXXXXX")).string();
  const int fd = ::mkstemp(name.data());
  if (fd < 0) {
    const int error = errno;
    fail("cannot write " + path.string(), error);
  }
  const fs::path tmp = name;
  ::fchmod(fd, 0644);  // mkstemp makes it 0600; results are for everyone who may read the folder
  const auto give_up = [&](int error) {
    ::close(fd);
    ::unlink(tmp.c_str());
    fail("cannot write " + path.string(), error);
  };
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : ENOSPC;
      give_up(error);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int error = errno;
    give_up(error);
  }
  if (::close(fd) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    fail("cannot write " + path.string(), error);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(tmp.c_str());
    fail("cannot write " + path.string(), error);
  }
  sync(folder_of(path), O_RDONLY | O_DIRECTORY);
}

void check_file_target(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw WriteError("cannot write " + path.string() + ": it is a folder");
  check_folder_writable(folder_of(path), path);
}

void check_folder_target(const fs::path& path) {
  std::error_code ec;
  if (fs::exists(path, ec) && !fs::is_directory(path, ec)) {
    throw WriteError("cannot write " + path.string() + ": it exists and is not a folder");
  }
  check_folder_writable(folder_of(path.lexically_normal()), path);
}

StagedFolder::StagedFolder(fs::path target) : target_(std::move(target)) {
  if (target_.filename().empty()) target_ = target_.parent_path();  // "out/" names "out"
  const std::string prefix = target_.filename().string() + ".staging-" + host_name() + "-";
  staging_ = target_.string() + ".staging-" + run_tag();
  remove_dead_leftovers(folder_of(target_), prefix);
  std::error_code ec;
  fs::remove_all(staging_, ec);  // a leftover of a killed run with this pid
  if (!fs::create_directory(staging_, ec)) fail("cannot create " + staging_.string(), ec.value());
}

StagedFolder::~StagedFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagedFolder::commit() {
  for (const auto& entry : fs::directory_iterator(staging_)) {
    if (entry.is_regular_file()) sync(entry.path(), O_RDONLY);
  }
  sync(staging_, O_RDONLY | O_DIRECTORY);
  std::error_code ec;
  if (fs::exists(target_, ec)) {
    // One rename that swaps the two folders: no moment without a result.
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
      committed_ = true;
      fs::remove_all(staging_, ec);  // now the old folder
    } else if (errno == EINVAL || errno == ENOSYS) {
      // A file system without the exchange (NFS, some FUSE): the old folder
      // is renamed aside first, leaving a moment with no folder, never a mix.
      const fs::path old = target_.string() + ".old-" + run_tag();
      if (std::rename(target_.c_str(), old.c_str()) != 0) {
        const int error = errno;
        fail("cannot replace " + target_.string(), error);
      }
      if (std::rename(staging_.c_str(), target_.c_str()) != 0) {
        const int error = errno;
        std::rename(old.c_str(), target_.c_str());  // put the earlier result back
        fail("cannot replace " + target_.string(), error);
      }
      committed_ = true;
      fs::remove_all(old, ec);
    } else {
      const int error = errno;
      fail("cannot replace " + target_.string(), error);
    }
  } else {
    if (std::rename(staging_.c_str(), target_.c_str()) != 0) {
      const int error = errno;
      fail("cannot create " + target_.string(), error);
    }
    committed_ = true;
  }
  sync(folder_of(target_), O_RDONLY | O_DIRECTORY);
}

void check_output_folder(const fs::path& path, const std::string& command) {
  std::error_code ec;
  fs::path target = fs::absolute(path).lexically_normal();
  if (target.filename().empty()) target = target.parent_path();  // "out/" is "out"
  if (fs::exists(target, ec)) {  // filled file by file: the folder itself must take files; its parent need not
    if (!fs::is_directory(target, ec)) throw WriteError("cannot write " + path.string() + ": it exists and is not a folder");
    check_folder_writable(target, path);
    if (!command.empty()) check_folder_owner(target, path, command);
    return;
  }
  fs::path existing = target;
  while (!fs::exists(existing, ec) && existing != existing.parent_path()) existing = existing.parent_path();
  if (!fs::is_directory(existing, ec)) {
    throw WriteError("cannot make " + path.string() + ": " + existing.string() + " is not a folder");
  }
  if (::access(existing.c_str(), W_OK | X_OK) != 0) {
    const int error = errno;
    fail("cannot make " + path.string() + " in " + existing.string(), error);
  }
}

void make_output_folder(const std::filesystem::path& path, const std::string& command) {
  check_output_folder(path, command);
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) throw WriteError("cannot create " + path.string() + ": " + ec.message());
  if (!command.empty() && !fs::exists(path / (kMarkerPrefix + command), ec)) {
    write_file_atomically(path / (kMarkerPrefix + command),
                          "elbench " + command + " writes this folder; another command refuses it as its --out\n");
  }
}

void check_not_an_input(const fs::path& path, const std::string& option, const std::vector<fs::path>& inputs) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return;
  for (const fs::path& input : inputs) {
    if (fs::equivalent(path, input, ec)) {
      throw WriteError(option + " " + path.string() + ": is " + input.string() +
                       ", which this command reads; writing it would destroy it, so name another file");
    }
  }
}

}  // namespace elbench::io
