#include "cli_support.hpp"

#include <cstdlib>
#include <iostream>
#include <sstream>

#include "elbench/base/printable.hpp"
#include "elbench/base/read_file.hpp"
#include "elbench/io/json_summary.hpp"
#include "elbench/scenario/load_scenario.hpp"
#include "plugins.hpp"

namespace elbench::cli {

std::vector<std::string> split_commas(const std::string& list) {
  std::vector<std::string> out;
  std::istringstream is(list);
  for (std::string item; std::getline(is, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

std::vector<std::string> controller_list(const po::variables_map& vm) {
  const std::vector<std::string> names = split_commas(vm["controllers"].as<std::string>());
  if (names.empty()) throw UsageError("--controllers: name at least one controller");
  return names;
}

io::ProgressStyle progress_option(const po::variables_map& vm) {
  try {
    return io::progress_style(vm.count("no-progress") > 0);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

unsigned thread_option(const po::variables_map& vm) {
  const long n = vm["threads"].as<long>();
  if (n < 0 || n > 1024) throw UsageError("--threads: must be 0 (one per core) to 1024, got " + std::to_string(n));
  return static_cast<unsigned>(n);
}

bool dry_run() {
  const char* env = std::getenv("ELBENCH_DRY_RUN");
  if (!env) return false;
  std::string value(env);
  for (char& c : value) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* yes : {"1", "true", "yes", "on"}) {
    if (value == yes) return true;
  }
  for (const char* no : {"", "0", "false", "no", "off"}) {
    if (value == no) return false;
  }
  // A typo must not decide whether the work runs: "flase" is neither.
  throw UsageError("ELBENCH_DRY_RUN: expected 1, true, yes or on (a dry run) or 0, false, no or off (none), got '" +
                   printable(env) + "'");
}

int dry_run_done(const std::string& command) {
  std::cerr << "elbench " << command << ": checked (ELBENCH_DRY_RUN is set): nothing run, nothing written\n";
  return 0;
}

std::vector<std::filesystem::path> command_inputs(const po::variables_map& vm, const std::string& scenario,
                                                  const std::string& plant_file) {
  std::vector<std::filesystem::path> inputs{scenario};
  if (!plant_file.empty()) inputs.emplace_back(plant_file);
  if (vm.count("plugin")) {
    for (const auto& p : vm["plugin"].as<std::vector<std::string>>()) inputs.emplace_back(p);
  }
  return inputs;
}

std::string path_option(const po::variables_map& vm, const char* name) {
  const std::string path = vm[name].as<std::string>();
  if (path.empty()) throw UsageError(std::string("--") + name + ": needs a path, got an empty one");
  return path;
}

namespace {

/// Whether `token` is a number as a whole ("10", "-30", "-.5", "-1e-3").
bool number(const std::string& token) {
  if (token.empty()) return false;
  char* end = nullptr;
  std::strtod(token.c_str(), &end);
  return end == token.c_str() + token.size();
}

/// Boost reads "--q-deg 0 -30" as an unknown option "-30". No elbench
/// option is named by a digit, so where the numbers after a long option
/// include a negative one, each is that option's value, written
/// "--q-deg=0 --q-deg=-30" for the parser (a multi-value option must then be
/// composing, as --q-deg is; "--threads -1" becomes "--threads=-1").
std::vector<std::string> with_negative_values_attached(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& token = args[i];
    out.push_back(token);
    if (token.rfind("--", 0) != 0 || token.size() <= 2 || token.find('=') != std::string::npos) continue;
    std::size_t end = i + 1;
    bool negative = false;
    for (; end < args.size() && number(args[end]); ++end) negative = negative || args[end][0] == '-';
    if (!negative) continue;
    out.pop_back();
    for (std::size_t k = i + 1; k < end; ++k) out.push_back(token + "=" + args[k]);
    i = end - 1;
  }
  return out;
}

}  // namespace

po::variables_map parse_command(const std::vector<std::string>& args, const po::options_description& visible,
                                const po::options_description& hidden, const char* positional, int count) {
  po::options_description all;
  all.add(visible).add(hidden);
  po::positional_options_description where;
  where.add(positional, count);
  po::variables_map vm;
  po::store(po::command_line_parser(with_negative_values_attached(args)).options(all).positional(where).run(), vm);
  po::notify(vm);
  return vm;
}

void load_plugin_options(const po::variables_map& vm) {
  if (vm.count("plugin")) load_plugins(vm["plugin"].as<std::vector<std::string>>());
}

po::variables_map parse_scenario_command(const std::vector<std::string>& args, const po::options_description& visible) {
  po::options_description hidden;
  hidden.add_options()("scenario", po::value<std::string>());
  return parse_command(args, visible, hidden, "scenario", 1);
}

std::vector<std::string> plugin_digests(const po::variables_map& vm) {
  std::vector<std::string> digests;
  if (!vm.count("plugin")) return digests;
  for (const auto& plugin : vm["plugin"].as<std::vector<std::string>>()) {
    digests.push_back(io::sha256_hex(read_regular_file(plugin)));  // loaded already: it is there
  }
  return digests;
}

experiment::Inputs study_inputs(const po::variables_map& vm, const std::string& text, const std::string& file,
                                const std::vector<std::string>& sets) {
  return {text, file, sets, plugin_digests(vm)};
}

/// Parses "K/N" with 0 <= K < N <= 1e6 (more shards than that many runs is
/// a slip, and a huge N would overflow the shard's run loop).
std::pair<long, long> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    // Digits and one slash, nothing else: std::stol would also take " 0" or "+1".
    if (text.find_first_not_of("0123456789/") != std::string::npos) throw std::invalid_argument("not digits");
    std::size_t used_k = 0, used_n = 0;
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    const long k = std::stol(text.substr(0, slash), &used_k), n = std::stol(text.substr(slash + 1), &used_n);
    if (used_k != slash || used_n != text.size() - slash - 1 || n < 1 || n > 1000000 || k < 0 || k >= n) {
      throw std::invalid_argument("range");
    }
    return {k, n};
  } catch (const std::exception&) {
    throw UsageError("--shard: expected K/N with 0 <= K < N <= 1000000, got '" + text + "'");
  }
}

std::string default_folder(const std::string& prefix, const std::string& name) {
  std::string safe = name;
  for (char& ch : safe) {
    if (ch == '/' || ch == '\\') ch = '_';
  }
  return prefix + "-" + safe;
}

std::string command_line(const std::string& command, const std::vector<std::string>& args) {
  std::string line = "elbench " + command;
  for (const auto& a : args) line += " " + a;
  return line;
}

}  // namespace elbench::cli
