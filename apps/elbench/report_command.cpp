// elbench report: one self-contained HTML page from runs, sweeps and tunes.
#include <filesystem>
#include <iostream>

#include "cli_support.hpp"
#include "elbench/io/atomic_output.hpp"
#include "elbench/report/report.hpp"
#include "elbench/report/report_inputs.hpp"

namespace elbench::cli {
namespace {

/// -o must not replace what the report reads: an input file, or a file an
/// input folder holds that a report reads (its summary.json, runs.csv, a
/// trace or a journal: .json, .csv and .npy files).
void check_not_over_inputs(const std::string& out, const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  io::check_not_an_input(out, "-o", {inputs.begin(), inputs.end()});
  std::error_code ec;
  const fs::path file(out);
  const std::string ext = file.extension().string();
  if (!fs::exists(file, ec) || (ext != ".json" && ext != ".csv" && ext != ".npy")) return;
  const fs::path folder = file.parent_path().empty() ? fs::path(".") : file.parent_path();
  for (const std::string& input : inputs) {
    if (fs::is_directory(input, ec) && fs::equivalent(folder, input, ec)) {
      throw io::WriteError("-o " + out + ": a file of the input folder " + input +
                           ", which the report reads; writing it would destroy it, so name another file");
    }
  }
}

}  // namespace

po::options_description report_options() {
  po::options_description o("report options");
  o.add_options()("output,o", po::value<std::string>(), "the HTML file to write (required)")(
      "title", po::value<std::string>(), "the report's heading (default: its scenarios' names)")(
      "help,h", "print this help");
  return o;
}

int report_command(const std::vector<std::string>& args) {
  const po::options_description opts = report_options();
  po::options_description hidden;
  hidden.add_options()("input", po::value<std::vector<std::string>>());
  const po::variables_map vm = parse_command(args, opts, hidden, "input", -1);
  if (vm.count("help")) {
    std::cout << kUsage << "\n" << opts;
    return 0;
  }
  if (!vm.count("input")) throw UsageError("report needs at least one INPUT: a run's JSON or trace folder, a sweep or a tune folder");
  if (!vm.count("output")) throw UsageError("report needs -o FILE.html");
  const std::string out = path_option(vm, "output");
  const auto inputs = vm["input"].as<std::vector<std::string>>();
  check_not_over_inputs(out, inputs);
  // Before the work, not after it. Its folder is made as an --out folder is.
  const std::filesystem::path folder = std::filesystem::path(out).parent_path();
  if (dry_run()) {  // its inputs are other commands' outputs: read when it runs
    if (folder.empty() || std::filesystem::is_directory(folder)) {
      io::check_file_target(out);
    } else {
      io::check_output_folder(folder, "");
    }
    return dry_run_done("report");
  }
  if (!folder.empty()) io::make_output_folder(folder, "");
  io::check_file_target(out);
  const std::string command = command_line("report", args);
  std::string html;
  try {
    html = report::make_report(inputs,
                               vm.count("title") ? vm["title"].as<std::string>() : "", command);
  } catch (const report::InputError& e) {
    std::cerr << "elbench report: " << e.what() << "\n";
    return 2;
  }
  io::write_file_atomically(out, html);
  std::cout << "wrote " << out << "\n";
  return 0;
}

}  // namespace elbench::cli
