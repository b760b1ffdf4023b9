// The `ppcbed` command line (README.md; exit codes: exit_codes.h, docs/errors.md).
#pragma once

namespace ppcbed {

int RunCli(int argc, char** argv);

}  // namespace ppcbed
