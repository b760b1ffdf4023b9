#include "cli_app.h"

#include <CLI/CLI.hpp>

#include <vector>

#include "exit_codes.h"
#include "mujoco_error.h"
#include "subcommands.h"

namespace ppcbed {

int RunCli(int argc, char** argv) {
  InstallMujocoHandlers();
  CLI::App app{"ppcbed: a MuJoCo testbed for prescribed performance control under input saturation"};
  app.require_subcommand(1);
  const std::vector<Subcommand> subcommands = {
      AddRunCommand(app),   AddCompareCommand(app),    AddListCommand(app), AddPaperCommand(app),
      AddSweepCommand(app), AddSweepMergeCommand(app), AddPlotCommand(app), AddTableCommand(app),
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  for (const auto& s : subcommands) {
    if (s.command->parsed()) return ExitCodeOf(s.run);
  }
  return kExitInternal;
}

}  // namespace ppcbed
