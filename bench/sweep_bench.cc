// Sweep benchmarks, measured in one run:
//   1. scaling: runs per second with 2 threads against 1 (E3 on MuJoCo, sappc, 64 points of
//      5 s, the paper's run, and of 1 s, where the serial setup and heat maps weigh more);
//   2. memory: peak resident memory after a 9×9 and after an 81×81 E2 sweep (both
//      controllers) — rows stream to disk, so the peak must not grow with the number of runs;
//   3. the wall time of that 81×81 E2 map (13 122 runs of 10 s).
//   build/bench/sweep_bench [--quick]   (--quick: small grids, to check that it runs)
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>

#include "plant/mujoco_error.h"
#include "study/sweep/sweep.h"

namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

double PeakRssMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

double Sweep(const std::string& scenario, std::vector<std::string> grids, std::vector<std::string> sets,
             std::vector<std::string> controllers, int threads, const std::string& name, long* runs) {
  ppcbed::SweepOptions o;
  o.scenario = std::string(PPCBED_SOURCE_DIR) + "/scenarios/paper/" + scenario;
  o.grids = std::move(grids);
  o.sets = std::move(sets);
  o.controllers = std::move(controllers);
  o.threads = threads;
  o.force = true;
  o.out_dir = (fs::temp_directory_path() / ("ppcbed_sweep_bench_" + name)).string();
  const auto start = Clock::now();
  ppcbed::RunSweep(o);
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  fs::remove_all(o.out_dir);
  *runs = 1;
  for (const auto& g : o.grids) {
    const size_t colon = g.rfind(':');
    *runs *= std::stol(g.substr(colon + 1));
  }
  *runs *= std::max<long>(1, static_cast<long>(o.controllers.size()));
  return wall;
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  ppcbed::MujocoWarningRecorder recorder;
  long runs = 0;
  const std::string n_scale = quick ? "8" : "64";
  Sweep("e3_sappc.yaml", {"initial.x1=-1:1:8"}, {"duration=1"}, {}, 2, "warmup", &runs);  // page cache, allocator
  for (const char* duration : {"5", "1"}) {
    const std::vector<std::string> sets = {std::string("duration=") + duration};
    const double one = Sweep("e3_sappc.yaml", {"initial.x1=-1:1:" + n_scale}, sets, {}, 1, "t1", &runs);
    const double two = Sweep("e3_sappc.yaml", {"initial.x1=-1:1:" + n_scale}, sets, {}, 2, "t2", &runs);
    std::printf("scaling (E3 MuJoCo sappc, %ld runs of %s s): 1 thread %.1f runs/s, 2 threads %.1f runs/s, ratio %.2f\n",
                runs, duration, runs / one, runs / two, one / two);
  }

  const std::string small = quick ? "3" : "9", large = quick ? "6" : "81";
  Sweep("e2_gppc.yaml", {"initial.x1=-8:8:" + small, "initial.x2=-8:8:" + small}, {}, {"sappc", "gppc"}, 2, "small", &runs);
  const double rss_small = PeakRssMiB();
  const long small_runs = runs;
  const double wall = Sweep("e2_gppc.yaml", {"initial.x1=-8:8:" + large, "initial.x2=-8:8:" + large}, {},
                            {"sappc", "gppc"}, 2, "large", &runs);
  const double rss_large = PeakRssMiB();
  std::printf("memory: peak RSS %.1f MiB after %ld runs, %.1f MiB after %ld more (ratio %.3f)\n", rss_small, small_runs,
              rss_large, runs, rss_large / rss_small);
  std::printf("E2 %sx%s map, both controllers, 2 threads: %ld runs in %.1f s (%.0f runs/s)\n", large.c_str(),
              large.c_str(), runs, wall, runs / wall);
  return 0;
}
