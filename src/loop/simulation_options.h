// What the closed loop is told to do: how long, how often the controller acts, from where,
// what it tracks, and when a run has settled or diverged (simulation.h runs it).
#pragma once

#include <Eigen/Core>
#include <atomic>

#include "loop/performance_spec.h"
#include "loop/stressors/actuator_channel.h"
#include "loop/stressors/sensor_channel.h"
#include "math/signals.h"

namespace ppcbed {

struct SimulationOptions {
  double duration = 0.0;         // s
  double control_period = 0.0;   // s
  Eigen::VectorXd x0;            // initial plant state
  SignalSpec reference;
  double settling_band = 0.01;   // |e| band for the settling time, m
  double divergence_limit = 1e6; // |x_i| above this ends the run as diverged
  long trace_every = 1;          // write every n-th control update to the trace (metrics use all)
  PerformanceSpec spec;          // the required envelope ρ(t), judged for every controller
  SensorSpec sensors;            // what the controller measures (sampled loop only)
  ActuatorSpec actuator;         // what reaches the plant of its command (sampled loop only)
  const std::atomic<bool>* stop = nullptr;  // set asynchronously (signal) to end as interrupted
};

}  // namespace ppcbed
