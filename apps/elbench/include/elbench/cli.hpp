// elbench's command line as a function: a program of your own registers its
// controllers (plants, schemes) and hands over to it, and gets the same
// run, sweep and merge commands, tables, traces and sweeps as `elbench`.
#pragma once

namespace elbench::cli {

/// Runs `elbench ARGS...` (argv[0] is the program's name) and returns its
/// exit code: 0 every controller ran (whatever its outcome); 1 the run could
/// not start or its output could not be written; 2 bad command line or
/// scenario. Errors are printed to stderr; it does not throw.
int main(int argc, char** argv);

}  // namespace elbench::cli
