// What the elbench commands share: usage text, errors, option parsing.
#pragma once

#include <boost/program_options.hpp>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "elbench/experiment/inputs.hpp"
#include "elbench/io/progress.hpp"

namespace elbench::cli {

namespace po = boost::program_options;

inline constexpr const char* kUsage =
    "usage: elbench run SCENARIO.yaml [--controllers a,b,...] [--set key.path=value ...]\n"
    "                                 [--json FILE] [--csv DIR] [--repeat R [--against NAME]] [--plugin LIB.so ...]\n"
    "                                 [--quiet]\n"
    "       elbench sweep SCENARIO.yaml [--out DIR] [--threads N] [--shard K/N] [--set ...] [--controllers ...]\n"
    "                                   [--against NAME]\n"
    "       elbench merge DIR... [--out DIR]\n"
    "       elbench break SCENARIO.yaml --axis KEY --from A --to B [--log] [--steps K] [--replicas R] [--share S]\n"
    "                                   [--perturbation-deg D] [--controllers ...] [--set ...] [--json FILE]\n"
    "       elbench tune SCENARIO.yaml --budget N [--out DIR] [--controllers ...] [--threads N] [--seed S] [--seeds K]\n"
    "                                  [--set ...] | elbench tune --list\n"
    "       elbench suite SUITE.yaml [--out DIR] [--threads N] [--shard K/N]\n"
    "       elbench report INPUT... -o REPORT.html [--title TEXT]\n"
    "       elbench inspect FILE.urdf|FILE.xml [--base LINK] [--tip LINK] [--q-deg Q...] [--lock NAME=VALUE ...]\n"
    "                                          [inertia remedies: --balance-inertia, --bound-mass KG, ...]\n"
    "       elbench check FILE.urdf|FILE.xml|SCENARIO.yaml [--tip LINK] [--set ...] [inertia remedies]\n"
    "       elbench gains [TYPE ...] [--dofs N]\n"
    "       elbench --help | --version\n";

/// Bad command-line usage: exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Parses --shard's "K/N" with 0 <= K < N <= 1e6 (more shards than that
/// is a slip, and a huge N would overflow a shard's loop); UsageError else.
std::pair<long, long> parse_shard(const std::string& text);

/// The folder a command writes when --out is not given: PREFIX-NAME in the
/// working folder, NAME's path separators made '_' (a
/// scenario's name must not steer it elsewhere: "../x" would).
std::string default_folder(const std::string& prefix, const std::string& name);

/// "elbench COMMAND ARGS...", as typed: what an output records as the command that made it.
std::string command_line(const std::string& command, const std::vector<std::string>& args);

/// "a,b,,c" → {a, b, c}.
std::vector<std::string> split_commas(const std::string& list);

/// The names of --controllers; UsageError when it names none.
std::vector<std::string> controller_list(const po::variables_map& vm);

/// --threads N, 0 ≤ N ≤ 1024 (0: one per core); UsageError otherwise.
unsigned thread_option(const po::variables_map& vm);

/// --no-progress's help, the same for every command.
inline constexpr const char* kNoProgressHelp =
    "show no progress on stderr (also ELBENCH_PROGRESS=0; ELBENCH_PROGRESS=live|lines chooses the style)";

/// How progress shows on stderr: off with --no-progress, else by
/// ELBENCH_PROGRESS and whether stderr is a terminal; UsageError for a bad
/// ELBENCH_PROGRESS.
io::ProgressStyle progress_option(const po::variables_map& vm);

/// Whether ELBENCH_DRY_RUN asks for a dry run (1, true, yes or on; 0, false,
/// no, off, empty or unset do not; anything else is a UsageError): each command then checks
/// what it is given (the command line, the scenario with its overrides,
/// plugins, the places it would write) and stops before the work, saying
/// so on stderr. A study checked before it is queued; how CI runs every
/// command the docs show.
bool dry_run();
/// Says on stderr that `command` was checked and nothing run; returns 0, its exit status.
int dry_run_done(const std::string& command);

/// The value of a path option (--json, --csv, --out); UsageError when empty.
std::string path_option(const po::variables_map& vm, const char* name);

/// The files a scenario command reads: the scenario, its plant's file
/// ("" for none) and the --plugin files; an output must be none of them.
std::vector<std::filesystem::path> command_inputs(const po::variables_map& vm, const std::string& scenario,
                                                  const std::string& plant_file);

/// The --threads option both commands take, as a signed number so that
/// "-1" is refused by thread_option rather than wrapped.
inline po::typed_value<long>* threads_value() { return po::value<long>()->default_value(0); }

/// --plugin FILE, repeatable: run and sweep take it.
inline const char* const kPluginHelp =
    "load a plugin (a shared library built with elbench/plugin.hpp) before reading the scenario; repeatable";

/// Loads the --plugin files given (plugins.hpp); before any scenario is read.
void load_plugin_options(const po::variables_map& vm);

/// Parses a command's options; `positional` takes `count` values (−1: all
/// the rest) and is declared in `hidden` so --help does not list it.
po::variables_map parse_command(const std::vector<std::string>& args, const po::options_description& visible,
                                const po::options_description& hidden, const char* positional, int count);

/// The loaded --plugin files' SHA-256s: results made with other plugin
/// builds are other results (none without plugins).
std::vector<std::string> plugin_digests(const po::variables_map& vm);

/// What a study's results depend on (experiment/inputs.hpp): the scenario's
/// text and file, the --set overrides, the plugins loaded.
experiment::Inputs study_inputs(const po::variables_map& vm, const std::string& text, const std::string& file,
                                const std::vector<std::string>& sets);

/// parse_command for a command whose one positional argument is SCENARIO.yaml.
po::variables_map parse_scenario_command(const std::vector<std::string>& args, const po::options_description& visible);

/// The commands, each taking the arguments after its name; they return the
/// exit code and throw UsageError, ScenarioError or std::exception.
int run_command(const std::vector<std::string>& args);
int sweep_command(const std::vector<std::string>& args);
int merge_command(const std::vector<std::string>& args);
int break_command(const std::vector<std::string>& args);
int tune_command(const std::vector<std::string>& args);
int report_command(const std::vector<std::string>& args);
int suite_command(const std::vector<std::string>& args);
int inspect_command(const std::vector<std::string>& args);
int check_command(const std::vector<std::string>& args);
int gains_command(const std::vector<std::string>& args);
po::options_description run_options();
po::options_description sweep_options();
po::options_description break_options();
po::options_description tune_options();
po::options_description report_options();
po::options_description suite_options();
po::options_description inspect_options();
po::options_description check_options();
po::options_description gains_options();

}  // namespace elbench::cli
