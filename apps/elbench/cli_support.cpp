#include "cli_support.hpp"

#include <fstream>
#include <sstream>

namespace elbench::cli {

std::vector<std::string> split_commas(const std::string& list) {
  std::vector<std::string> out;
  std::istringstream is(list);
  for (std::string item; std::getline(is, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

po::variables_map parse_command(const std::vector<std::string>& args, const po::options_description& visible,
                                const po::options_description& hidden, const char* positional, int count) {
  po::options_description all;
  all.add(visible).add(hidden);
  po::positional_options_description where;
  where.add(positional, count);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(all).positional(where).run(), vm);
  po::notify(vm);
  return vm;
}

}  // namespace elbench::cli
