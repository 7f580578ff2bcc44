// The drumseg subcommands. Each takes the arguments after its name and
// returns the process exit code; bad input throws UsageError (exit 2).
#pragma once

#include <string>
#include <vector>

namespace drumseg::app {

using Args = std::vector<std::string>;

int run_theory(const Args& args);
int run_simulate(const Args& args);
int run_reproduce(const Args& args);
int run_sweep(const Args& args);
int run_analyze(const Args& args);
int run_classify(const Args& args);
int run_plot(const Args& args);
int run_report(const Args& args);
int run_export(const Args& args);
int run_state(const Args& args);
int run_verify(const Args& args);

}  // namespace drumseg::app
