// The elbench executable: the library's command line, nothing added.
#include "elbench/cli.hpp"

int main(int argc, char** argv) { return elbench::cli::main(argc, argv); }
