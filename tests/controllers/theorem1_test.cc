// Theorem 1 on the paper's first-order example (E1): ẋ1 = u + θ x1, θ = 1, no saturation,
// no disturbance, law (11). Claim: −p(t) < e(t) < p(t) < P(t) for all t. The plant runs on
// the reference ODE engine (Dormand–Prince, tolerance 1e-10) with a control period of
// 0.1 ms, close to the continuous-time setting of the theorem.
#include <gtest/gtest.h>

#include "controllers/ppc/ppc_backstepping.h"
#include "loop/simulation.h"
#include "plant/ode_plant.h"
#include "trace_capture.h"

namespace ppcbed::ppc {
namespace {


struct Theorem1Case {
  double e0;
  PsiForm form;
};

class Theorem1Test : public ::testing::TestWithParam<Theorem1Case> {};

TEST_P(Theorem1Test, ErrorStaysInsideThePerformanceIndexFunction) {
  const Theorem1Case param = GetParam();
  PpcParams p;
  p.decay = DecayLaw::kAdaptive;
  p.c = {5};
  p.gamma = Eigen::MatrixXd::Identity(1, 1);
  p.psi_inf = 0.05;
  p.theta_max = 2;
  p.theta_hat0 = Eigen::VectorXd::Zero(1);
  p.phi = {Regressor::FromMatrix({{1}})};
  p.saturation = false;
  p.rho1 = 1;
  p.eps0 = 0;
  p.psi_form = param.form;
  const PpcBackstepping controller(p, 1);

  OdePlantSpec plant_spec;
  plant_spec.theta = Eigen::VectorXd::Ones(1);
  plant_spec.phi = {Regressor::FromMatrix({{1}})};
  plant_spec.control_period = 1e-4;
  OdePlant plant(plant_spec);

  SimulationOptions options;
  options.duration = 10;
  options.control_period = 1e-4;
  options.x0 = Eigen::VectorXd::Constant(1, param.e0);  // y_d = 0
  options.reference.type = "constant";
  options.divergence_limit = 1e12;
  testing::TraceCapture sink;
  const RunMetrics m = Simulate(plant, controller, options, &sink);
  ASSERT_EQ(m.status, RunStatus::kOk) << m.reason;
  const int e = sink.Column("e"), pif = sink.Column("p"), P = sink.Column("P");
  double worst = 0;
  for (const auto& row : sink.rows) {
    worst = std::max(worst, std::abs(row[e]) / row[pif]);
    ASSERT_LT(row[pif], row[P]) << "p < P at t = " << row[0];
  }
  EXPECT_LT(worst, 1.0) << "max |e|/p";
  EXPECT_LT(m.final_abs_e, p.psi_inf);
  RecordProperty("max_e_over_p", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(E1InitialErrors, Theorem1Test,
                         ::testing::Values(Theorem1Case{-10, PsiForm::kRate}, Theorem1Case{-2, PsiForm::kRate},
                                           Theorem1Case{0.5, PsiForm::kRate}, Theorem1Case{3, PsiForm::kRate},
                                           Theorem1Case{20, PsiForm::kRate}, Theorem1Case{-2, PsiForm::kLiteral},
                                           Theorem1Case{3, PsiForm::kLiteral}, Theorem1Case{20, PsiForm::kLiteral}),
                         [](const auto& test_info) {
                           std::string name = (test_info.param.form == PsiForm::kRate ? "Rate_e0_" : "Literal_e0_") +
                                              std::to_string(static_cast<int>(test_info.param.e0 * 10));
                           std::replace(name.begin(), name.end(), '-', 'm');
                           return name;
                         });

}  // namespace
}  // namespace ppcbed::ppc
