// The `ppcbed` command line: subcommands and their exit codes (docs in README.md).
#pragma once

namespace ppcbed {

// Exit codes: 0 ok, 1 internal error, 2 bad input (scenario, model, flags, output folder),
// 3 funnel violated, 4 diverged, 130 interrupted.
int RunCli(int argc, char** argv);

}  // namespace ppcbed
