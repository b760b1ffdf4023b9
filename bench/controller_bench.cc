// Cost of one controller update next to the cost of one mj_step of the same model,
// measured in one run (ratios, not absolute times, are what carry between machines).
//   build/bench/controller_bench [iterations]
// Each figure is the best of 7 trials of `iterations` calls (default 200000). Last, the
// backstepping recursion alone (n ≥ 2): the straight-line program Evaluate runs against the nested
// dual numbers it was recorded from (EvaluateByDuals), with the program's size.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "controllers/ppc/ppc_backstepping.h"
#include "plant/mujoco_error.h"
#include "run/prepared_run.h"

namespace {

using Clock = std::chrono::steady_clock;

double BestNanosecondsPerCall(long iterations, const std::function<void()>& call) {
  double best = 1e300;
  for (int trial = 0; trial < 7; ++trial) {
    const auto start = Clock::now();
    for (long i = 0; i < iterations; ++i) call();
    const double ns = std::chrono::duration<double, std::nano>(Clock::now() - start).count() / iterations;
    best = std::min(best, ns);
  }
  return best;
}

// The recursion of each sappc case by program and by duals, at a point inside the funnel, and
// the size of its envelope program (0: the envelope runs its duals).
void PrintRecursionCosts(const std::string& root, long iterations) {
  std::printf("\n%-34s %9s %12s %12s %9s %10s %9s   %s\n", "recursion (sappc)", "program", "program ns", "duals ns",
              "speed-up", "record ms", "envelope", "program runner");
  for (const char* scenario : {"paper/e3_sappc", "msd_lag/e3_sappc", "higher_order/pendulum_lag_sappc",
                               "flexible_joint/track_sappc"}) {
    ppcbed::PreparedRun r = ppcbed::PrepareRun(root + "/scenarios/" + scenario + ".yaml", {});
    const auto& ppc = dynamic_cast<const ppcbed::ppc::PpcBackstepping&>(*r.controller);
    const auto& recursion = ppc.recursion();
    const ppcbed::TieredProgram* envelope = ppc.envelope().program();
    const int n = recursion.order();
    const std::vector<double> x = {0.3, -0.1, 0.5, 0.2}, theta(static_cast<size_t>(recursion.parameters()), 0.1);
    ppcbed::ppc::RecursionInput in;
    in.x = x.data();
    in.theta_hat = theta.data();
    in.yd = {0.2, 0.2, 1.0, -3.0, 4.0};
    in.beta = {0.8, -0.3, 0.2, 0.1, -0.05};
    double sink = 0;
    const double program = BestNanosecondsPerCall(iterations, [&] { sink += recursion.Evaluate(in).partial; });
    const double duals = BestNanosecondsPerCall(std::max(1L, iterations / (n >= 4 ? 20 : 1)),
                                                [&] { sink += recursion.EvaluateByDuals(in).partial; });
    const auto start = Clock::now();
    for (int k = 0; k < 5; ++k) ppcbed::ppc::BacksteppingRecursion again(recursion.design());
    const double record_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count() / 5;
    const std::string label = std::string(scenario) + " (n = " + std::to_string(n) + ")";
    std::printf("%-34s %9d %12.1f %12.1f %8.1fx %10.2f %9d   %s\n", label.c_str(), recursion.operations(), program,
                duals, duals / program, record_ms, envelope ? envelope->program().operations() : 0,
                recursion.program().runner().c_str());
    if (sink == 42.0) std::puts("");
  }
}

}  // namespace

int main(int argc, char** argv) {
  const long iterations = argc > 1 ? std::atol(argv[1]) : 200000;
  ppcbed::MujocoWarningRecorder recorder;
  const std::string root = PPCBED_SOURCE_DIR;

  // Bare mj_step of models/msd.xml (RK4, 1 ms), as MuJoCo's testspeed sample steps it.
  ppcbed::PreparedRun run = ppcbed::PrepareRun(root + "/scenarios/paper/e3_sappc.yaml", {});
  ppcbed::DataPtr data = ppcbed::MakeData(run.model.get());
  data->qpos[0] = 0.6;
  const double step_ns = BestNanosecondsPerCall(iterations, [&] {
    data->ctrl[0] = 5.0;
    mj_step(run.model.get(), data.get());
    if (data->time > 10) mj_resetData(run.model.get(), data.get());
  });

  std::printf("%-34s %12s %14s\n", "operation", "ns/call", "ratio to step");
  std::printf("%-34s %12.1f %14.3f\n", "mj_step (msd.xml, RK4)", step_ns, 1.0);
  // One update at a state inside the funnel after the start (δ > 0), for n = 1 … 4.
  struct Case {
    const char* scenario;
    std::vector<double> x;
  };
  const std::vector<Case> cases = {
      {"paper/e1_sappc", {0.3}},          {"paper/e1_gppc", {0.3}},
      {"paper/e3_sappc", {0.3, -0.1}},    {"paper/e3_gppc", {0.3, -0.1}},
      {"msd_pd", {0.3, -0.1}},            {"higher_order/pendulum_lag_sappc", {0.3, -0.1, 0.5}},
      {"higher_order/pendulum_lag_gppc", {0.3, -0.1, 0.5}},
      {"higher_order/flexible_joint_sappc", {0.3, -0.1, 0.5, 0.2}},
      {"higher_order/flexible_joint_gppc", {0.3, -0.1, 0.5, 0.2}}};
  for (const Case& c : cases) {
    ppcbed::PreparedRun r = ppcbed::PrepareRun(root + "/scenarios/" + c.scenario + ".yaml", {});
    ppcbed::ControlContext context;
    context.x = Eigen::Map<const Eigen::VectorXd>(c.x.data(), static_cast<Eigen::Index>(c.x.size()));
    context.reference.value = {0.2, 0.2, 1.0, -3.0, 4.0};
    context.input_limit = 20;
    context.t = 0.4;
    Eigen::VectorXd state = r.controller->InitialState(context);
    const auto names = r.controller->states().names();
    const auto delta = std::find(names.begin(), names.end(), "delta");
    if (delta != names.end()) state[delta - names.begin()] = 3.0;  // δ > 0 (sappc)
    ppcbed::ControlOutput out = ppcbed::SizedOutput(*r.controller);
    double sink = 0;
    const double ns = BestNanosecondsPerCall(iterations, [&] {
      context.t += 1e-9;
      r.controller->Evaluate(context, state, &out);
      sink += out.v;
    });
    if (out.funnel_violated) std::printf("(outside the funnel: %s)\n", c.scenario);
    const std::string label = r.controller->name() + " Evaluate (n = " + std::to_string(c.x.size()) + ")";
    std::printf("%-34s %12.1f %14.3f\n", label.c_str(), ns, ns / step_ns);
    if (sink == 42.0) std::puts("");  // keep the calls observable
  }
  PrintRecursionCosts(root, iterations);
  return 0;
}
