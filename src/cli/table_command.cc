// `ppcbed table RUN…`: prints report/run_table.h's table.
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

#include "cli/subcommands.h"
#include "study/run_table.h"

namespace ppcbed {

Subcommand AddTableCommand(CLI::App& app) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  CLI::App* table = app.add_subcommand("table", "print a markdown table comparing finished runs");
  table->add_option("runs", *dirs, "run folders (each with a summary.json)")->required();
  return {table, [dirs] {
            std::cout << RunTable(*dirs);
            return 0;
          }};
}

}  // namespace ppcbed
