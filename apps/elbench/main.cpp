// The elbench command line: wires arguments to the library, nothing more.
#include <iostream>

#include <boost/program_options.hpp>

#include "elbench/version.hpp"

namespace po = boost::program_options;

namespace {

constexpr const char* kUsage =
    "usage: elbench run SCENARIO.yaml [--controllers a,b,...] [--set key.path=value ...]\n"
    "                                 [--json FILE] [--csv DIR] [--quiet]\n"
    "       elbench --help | --version\n";

void print_version() {
  std::cout << "elbench " << elbench::kVersion << " (git " << elbench::kGitCommit << ", " << elbench::kCompiler
            << ", " << elbench::kBuildType << ")\n";
}

}  // namespace

int main(int argc, char** argv) {
  try {
    po::options_description global("Options");
    global.add_options()("help,h", "print this help and exit")("version", "print the version and exit");
    po::variables_map vm;
    po::store(po::command_line_parser(argc, argv).options(global).run(), vm);
    if (vm.count("help")) {
      std::cout << "elbench — benchmark controllers of Euler–Lagrange systems\n\n" << kUsage << "\n" << global;
      return 0;
    }
    if (vm.count("version")) {
      print_version();
      return 0;
    }
    std::cerr << kUsage;
    return 2;
  } catch (const po::error& e) {
    std::cerr << "elbench: " << e.what() << "\n" << kUsage;
    return 2;
  }
}
