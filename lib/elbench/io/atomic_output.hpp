// Results on disk are the old ones or the new ones, never a mix: a file or a
// folder is written beside its place under a temporary name, flushed to the
// disk, and renamed over it in one step.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace elbench::io {

/// An output that could not be written (the functions below throw it): the
/// command's own inputs were fine, so the command line exits 1, not 2.
struct WriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Writes `text` to `path` through a temporary file in the same folder,
/// fsync'ed, then renamed over `path`. On failure (a full disk, a file-size
/// limit, no such folder) `path` is untouched, the temporary is removed and
/// std::runtime_error says why. The temporary (.NAME.tmp-HOST-PID-XXXXXX)
/// of a run killed on this host is removed by the next write to `path`.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

/// Throws std::runtime_error, before any work is done, when `path` could not
/// be written: its folder is missing or not writable, or it is a folder.
void check_file_target(const std::filesystem::path& path);

/// Throws std::runtime_error, before any work is done, when a folder could
/// not be put at `path`: its parent is missing or not writable, or `path` is
/// something other than a folder.
void check_folder_target(const std::filesystem::path& path);

/// Throws std::runtime_error, making nothing, when the output folder `path`
/// could not be filled: where it exists it must be a folder elbench may
/// write into (its parent need not be); else the nearest folder that exists
/// above it must be one, to make it and its missing parents in. Before the
/// work, and a dry run's check.
///
/// `command` names the command whose results the folder holds ("sweep",
/// "tune", "suite"; "" for a folder no command owns, such as report's -o
/// file's). Such a folder carries the marker .elbench-COMMAND, and an
/// existing one is refused (WriteError) when it holds another command's
/// marker, or a summary.json without `command`'s marker: its results would
/// be replaced and the folder left a mix. `command`'s own folder is resumed.
void check_output_folder(const std::filesystem::path& path, const std::string& command);

/// Makes the output folder `path` (and its missing parents) before the work
/// of a command that fills it file by file (tune, suite, sweep, report's -o
/// folder), with `command`'s marker; throws std::runtime_error as
/// check_output_folder does, or when it cannot be made.
void make_output_folder(const std::filesystem::path& path, const std::string& command);

/// Throws WriteError, before the work, when the output `path` (given as
/// `option`) is one of the files `inputs` names: writing it would destroy
/// what the command reads (`run S.yaml --json S.yaml`).
void check_not_an_input(const std::filesystem::path& path, const std::string& option,
                        const std::vector<std::filesystem::path>& inputs);

/// A folder built beside `target` and swapped in whole by commit(): until
/// then a reader of `target` sees the old folder (or none), never a mix.
/// A staged folder that is never committed is removed.
class StagedFolder {
 public:
  /// Creates the staging folder `target.staging-HOST-PID` (the parent must exist),
  /// removing those of earlier runs on this host that were killed (no such process).
  explicit StagedFolder(std::filesystem::path target);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  /// Where to write the folder's files.
  const std::filesystem::path& path() const { return staging_; }

  /// fsyncs every file, then exchanges the staging folder with `target` in
  /// one rename (or renames it there when there is none) and removes the old.
  void commit();

 private:
  std::filesystem::path target_, staging_;
  bool committed_ = false;
};

}  // namespace elbench::io
