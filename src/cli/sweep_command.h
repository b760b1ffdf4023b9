// `ppcbed sweep`: closed-loop runs over a grid of scenario keys, in parallel, one row per run
// in sweep.csv (sweep_rows.h), heat maps per controller and metric, sweep.json.
//
// Rows are written in grid order whatever the thread count, so sweep.csv is identical for any
// --threads and, after sweep-merge, for any sharding. A run that violates its funnel or
// diverges is a row like any other; a grid point whose scenario is invalid is a row with
// status "invalid" and the message.
#pragma once

#include <atomic>
#include <string>
#include <vector>

namespace ppcbed {

struct SweepOptions {
  std::string scenario;                 // base scenario file
  std::vector<std::string> grids;       // "key=a:b:n" or "key=v1,v2,…"
  std::vector<std::string> sets;        // --set overrides applied to every run
  std::vector<std::string> controllers; // names or scenario files; empty: the scenario's own
  int threads = 0;                      // 0: the core count
  std::string shard = "1/1";
  bool resume = false;                  // skip indices already in <out>/sweep.csv
  bool force = false;                   // replace a finished sweep in <out>
  bool progress = true;                 // progress bar on stderr (only when it is a terminal)
  std::string out_dir;
  const std::atomic<bool>* stop = nullptr;
};

// Exit code: 0 complete, 130 interrupted. Throws ConfigError / InputError for bad input (the
// grid, the scenario at the first point, the output folder), IoError when sweep.csv cannot be
// written.
int RunSweep(const SweepOptions& options);

// What RunSweep checks before its first row: the grid, its size and threads, and the first point
// of every controller prepared. Throws as RunSweep does.
void CheckSweep(const SweepOptions& options);

// What a sweep of `options` writes into its sweep.json to say which sweep it is: its scenario,
// --set list and grid (controllers and axes). A merge compares shards against it.
struct SweepIdentity {
  std::string scenario;
  std::vector<std::string> sets;
  std::string grid_json;  // the grid as sweep.json holds it, dumped
};
SweepIdentity IdentityOf(const SweepOptions& options);

// The files a sweep in `out_dir` wrote (sweep.csv, sweep.json, its heat maps and report.html),
// removed for --force: what a replaced sweep leaves is never mixed with the new one.
void RemoveSweepFiles(const std::string& out_dir);

}  // namespace ppcbed
