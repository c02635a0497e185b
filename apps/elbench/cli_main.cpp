// The elbench command line: wires arguments to the library, nothing more.
// Exit codes: 0 every controller ran (whatever its outcome); 1 the run could
// not start or its output could not be written; 2 bad command line or scenario.
#include <csignal>
#include <iostream>

#include "cli_support.hpp"
#include "elbench/cli.hpp"
#include "elbench/scenario/scenario_error.hpp"
#include "elbench/experiment/build.hpp"

namespace elbench::cli {

int main(int argc, char** argv) {
  // Past a file-size limit, a write fails with EFBIG and the output code
  // says so (and keeps the old file); the default action kills silently.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    dry_run();  // a value it cannot read is refused before any command starts
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (!args.empty() && args[0] == "run") return run_command({args.begin() + 1, args.end()});
    if (!args.empty() && args[0] == "sweep") return sweep_command({args.begin() + 1, args.end()});
    if (!args.empty() && args[0] == "merge") return merge_command({args.begin() + 1, args.end()});
    if (!args.empty() && args[0] == "break") return break_command({args.begin() + 1, args.end()});
    if (!args.empty() && args[0] == "tune") return tune_command({args.begin() + 1, args.end()});
    if (!args.empty() && args[0] == "report") return report_command({args.begin() + 1, args.end()});
    if (!args.empty() && args[0] == "suite") return suite_command({args.begin() + 1, args.end()});
    if (!args.empty() && args[0] == "inspect") return inspect_command({args.begin() + 1, args.end()});
    if (!args.empty() && args[0] == "check") return check_command({args.begin() + 1, args.end()});
    if (!args.empty() && args[0] == "gains") return gains_command({args.begin() + 1, args.end()});
    po::options_description global("Options");
    global.add_options()("help,h", "print this help and exit")("version", "print the version and exit");
    po::variables_map vm;
    po::store(po::command_line_parser(args).options(global).run(), vm);
    if (vm.count("help")) {
      std::cout << "elbench — benchmark controllers of Euler–Lagrange systems\n\n"
                << kUsage << "\n" << global << "\n" << run_options() << "\n" << sweep_options() << "\n"
                << break_options() << "\n" << tune_options() << "\n" << suite_options() << "\n" << report_options() << "\n"
                << inspect_options() << "\n" << check_options() << "\n" << gains_options();
      return 0;
    }
    if (vm.count("version")) {
      const experiment::BuildInfo& build = experiment::this_build();
      std::cout << "elbench " << build.version << " (git " << build.commit << ", " << build.compiler << ", "
                << build.build_type << ")\n";
      return 0;
    }
    throw UsageError(args.empty() ? "no command given" : "unknown command '" + args[0] + "'");
  } catch (const scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const po::error& e) {
    std::cerr << "elbench: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const UsageError& e) {
    std::cerr << "elbench: " << e.what() << "\n" << kUsage;
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "elbench: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace elbench::cli
