// Jet instantiations of the rollout (the cost of a gradient): kept in one translation
// unit because they are slow to compile. One per registered law (closed_loop/registered_laws.hpp).
#include "objectives/jet_scalar.hpp"

#include <cmath>
#include <stdexcept>

#include "closed_loop/registered_laws.hpp"
#include "objectives/auv_objective.hpp"

namespace auvtune {
namespace {

template <int N, template <typename> class Controller>
double jet_gradient(const Scenario& scenario, double effort_per_n2s, const Eigen::VectorXd& theta,
                    Eigen::VectorXd* gradient) {
  using J = ceres::Jet<double, N>;
  J theta_jet[N];
  for (int i = 0; i < N; ++i) theta_jet[i] = J(theta[i], i);
  Indices<J> r = rollout<J, Controller>(scenario, theta_jet);
  // f_s = ITAE sum + (w / E_ref) ∫‖τ‖² dt (objectives/objective_spec.hpp); weight 0: the ITAE sum.
  if (effort_per_n2s != 0.0 && !r.nonfinite) r.objective = r.objective + J(effort_per_n2s) * r.control_effort_samples;
  gradient->resize(N);
  if (r.nonfinite || !std::isfinite(r.objective.a)) {  // scored as simulate() scores it
    gradient->setZero();
    return kNonFinitePenalty;
  }
  // A gradient that overflowed (derivatives of a chattering loop grow exponentially when
  // the boundary layer is thin: K/φ·h > 2 makes the discrete sliding dynamics unstable for
  // the tangent even though the state stays bounded) is reported as zero, never NaN.
  bool finite = true;
  for (int i = 0; i < N; ++i) finite = finite && std::isfinite(r.objective.v[i]);
  for (int i = 0; i < N; ++i) (*gradient)[i] = finite ? r.objective.v[i] : 0.0;
  return r.objective.a;
}

template <template <typename> class... Laws>
double dispatch(LawList<Laws...>, ControllerFamily family, const Scenario& scenario, double effort_per_n2s,
                const Eigen::VectorXd& theta, Eigen::VectorXd* gradient) {
  double value = 0.0;
  const bool found = ((family->name == Laws<double>::kName
                           ? (value = jet_gradient<Laws<double>::kParameters, Laws>(scenario, effort_per_n2s, theta, gradient), true)
                           : false) ||
                      ...);
  if (!found) throw std::logic_error("no Jet rollout registered for controller " + family->name);
  return value;
}

}  // namespace

double objective_gradient(ControllerFamily family, const Scenario& scenario, const Eigen::VectorXd& theta,
                          Eigen::VectorXd* gradient) {
  check_parameters(family, scenario, theta);
  return dispatch(RegisteredLaws{}, family, scenario, 0.0, theta, gradient);
}

double objective_gradient(ControllerFamily family, const Scenario& scenario, const ObjectiveSpec& spec,
                          const Eigen::VectorXd& theta, Eigen::VectorXd* gradient) {
  check_parameters(family, scenario, theta);
  const double effort = objective_kind(spec.kind).uses_effort ? spec.effort_weight / spec.effort_reference_n2s : 0.0;
  return dispatch(RegisteredLaws{}, family, scenario, effort, theta, gradient);
}

}  // namespace auvtune
