// `ppcbed plot RUN [--out FILE]`: the publication plot of a finished run (render/trace_plot.h).
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>

#include "subcommands.h"
#include "trace_plot.h"

namespace ppcbed {

Subcommand AddPlotCommand(CLI::App& app) {
  struct Options {
    std::string run_dir, out;
  };
  auto o = std::make_shared<Options>();
  CLI::App* plot = app.add_subcommand("plot", "plot a finished run: e(t) in its funnel, delta(t), v and u (PNG)");
  plot->add_option("run", o->run_dir, "run folder (with trace.csv and summary.json)")->required();
  plot->add_option("--out", o->out, "PNG file (default <run>/plot.png)");
  return {plot, [o] {
            const std::string png = o->out.empty() ? (std::filesystem::path(o->run_dir) / "plot.png").string() : o->out;
            PlotRun(o->run_dir, png);
            std::cout << png << "\n";
            return 0;
          }};
}

}  // namespace ppcbed
