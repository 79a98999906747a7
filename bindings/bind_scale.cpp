/// @file bind_scale.cpp
/// @brief Bindings of the issue-10 kernels: exact linear CA operations (ca_linear.hpp) and the
/// closest-approach reachability bound (reachability.hpp), for the oracle and property tests.
#include <string>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "uvswarm/ca_linear.hpp"
#include "uvswarm/check.hpp"
#include "uvswarm/imm_reach.hpp"
#include "uvswarm/imm_tracker.hpp"
#include "uvswarm/reachability.hpp"

namespace py = pybind11;
using namespace uvswarm;

namespace {
/// An IMM / CT track state from per-mode means, covariances (symmetrised) and probabilities.
ImmState imm_state_of(const std::vector<Vec7>& xs, const std::vector<Mat7>& Ps,
                      const std::vector<double>& mu) {
  UVSWARM_CHECK(xs.size() == Ps.size() && xs.size() == mu.size() && !xs.empty(),
                "xs, Ps and mu must have the same length >= 1 (got " << xs.size() << ", "
                                                                     << Ps.size() << ", "
                                                                     << mu.size() << ")");
  std::vector<SymMat7> packed;
  for (const Mat7& P : Ps) packed.emplace_back(Mat7(0.5 * (P + P.transpose())));
  ImmState s;
  s.x = xs;
  s.P = packed;
  s.mu = mu;
  return s;
}
}  // namespace

void bind_scale(py::module_& m) {
  m.def(
      "turn_track_trajectory",
      [](const std::vector<Vec7>& xs, const std::vector<Mat7>& Ps, const std::vector<double>& mu,
         const TrackManagerParams& p, double t0_s, double horizon_s, double dt_s) {
        return turn_track_trajectory(imm_state_of(xs, Ps, mu), p, t0_s, horizon_s, dt_s);
      },
      py::arg("xs"), py::arg("Ps"), py::arg("mu"), py::arg("params"), py::arg("t0_s"),
      py::arg("horizon_s"), py::arg("dt_s"),
      "Horizon prediction of a CT (one mode) / IMM (CA, CT) track state (imm_tracker.hpp).");
  m.def(
      "imm_prediction_envelope",
      [](const std::vector<Vec7>& xs, const std::vector<Mat7>& Ps, const std::vector<double>& mu,
         const TrackManagerParams& p, double t0_s, double dt_s, std::size_t n,
         const std::string& method) -> py::object {
        UVSWARM_CHECK(n >= 1 && n <= 100000, "n = " << n << " (allowed: [1, 100000])");
        UVSWARM_CHECK(method == "pairs" || method == "linear",
                      "method = '" << method << "' (allowed: 'pairs', 'linear')");
        PredictionEnvelope env;
        if (!imm_prediction_envelope(imm_state_of(xs, Ps, mu), p, t0_s, dt_s, n, env, nullptr,
                                     method == "pairs" ? EnvelopeMethod::Pairs
                                                       : EnvelopeMethod::Linear))
          return py::none();
        return py::make_tuple(env.ref_m, env.e_m, env.lambda_m2);
      },
      py::arg("xs"), py::arg("Ps"), py::arg("mu"), py::arg("params"), py::arg("t0_s"),
      py::arg("dt_s"), py::arg("n"), py::arg("method") = "pairs",
      "Envelope (ref_m, e_m, lambda_m2) of turn_track_trajectory's first n samples, or None "
      "(no claim); method 'pairs' (fifth pass, ct_reach.hpp) or 'linear' (fourth pass); "
      "imm_reach.hpp.");
  m.def(
      "envelope_closest_approach_lower_bound",
      [](const PredictedTrajectory& self, const std::vector<Vec2>& ref,
         const std::vector<double>& e, const std::vector<double>& lam, double t0_s, double dt_s,
         double sigma_scale) {
        UVSWARM_CHECK(ref.size() == e.size() && ref.size() == lam.size(),
                      "ref, e and lambda must have the same length");
        PredictionEnvelope env;
        env.t0_s = t0_s;
        env.dt_s = dt_s;
        env.ref_m = ref;
        env.e_m = e;
        env.lambda_m2 = lam;
        return envelope_closest_approach_lower_bound(self, env, sigma_scale);
      },
      py::arg("self_traj"), py::arg("ref_m"), py::arg("e_m"), py::arg("lambda_m2"),
      py::arg("t0_s"), py::arg("dt_s"), py::arg("sigma_scale") = 0.0,
      "Lower bound on the closest approach of self_traj and any trajectory in the envelope.");
  m.def(
      "ca_linear_predict",
      [](CaVec6 x, CaMat6 P, double dt_s, double q_jerk) {
        check_all_finite("x", x);
        check_all_finite("P", P);
        check_nonnegative("dt_s", dt_s);
        check_positive("q_jerk", q_jerk);
        ca_predict(x, P, dt_s, q_jerk);
        return py::make_tuple(x, P);
      },
      py::arg("x"), py::arg("P"), py::arg("dt_s"), py::arg("q_jerk"),
      "Exact CA prediction (x, P) -> (Phi x, Phi P Phi^T + Q) of the 2D track.");
  m.def(
      "ca_linear_update_state",
      [](CaVec6 x, CaMat6 P, const Eigen::Vector4d& z, const Eigen::Vector4d& sigma) {
        check_all_finite("x", x);
        check_all_finite("P", P);
        check_all_finite("z", z);
        for (int k = 0; k < 4; ++k) check_positive("sigma", sigma(k));
        const double nis = ca_update_state(x, P, z, sigma);
        return py::make_tuple(x, P, nis);
      },
      py::arg("x"), py::arg("P"), py::arg("z"), py::arg("sigma"),
      "Joseph-form Kalman update of the 2D CA track by a state message z = [p, v] with noise "
      "sigma; returns (x, P, NIS).");
  m.def(
      "ca_position_horizon",
      [](const CaVec6& x, const CaMat6& P, double q_jerk, double dt_s, std::size_t n) {
        check_all_finite("x", x);
        check_all_finite("P", P);
        check_positive("q_jerk", q_jerk);
        check_positive("dt_s", dt_s);
        UVSWARM_CHECK(n >= 1 && n <= 100000, "n = " << n << " (allowed: [1, 100000])");
        std::vector<Vec2> mean;
        std::vector<Mat2> cov;
        ca_position_horizon(x, P, q_jerk, dt_s, n, mean, cov);
        return py::make_tuple(mean, cov);
      },
      py::arg("x"), py::arg("P"), py::arg("q_jerk"), py::arg("dt_s"), py::arg("n"),
      "Closed-form position means and covariances of a CA track at k dt, k = 0..n-1.");
  m.def("closest_approach_lower_bound", &closest_approach_lower_bound, py::arg("self_traj"),
        py::arg("other_traj"), py::arg("sigma_scale") = 0.0,
        "Conservative lower bound on closest_approach(...).d_min_m (reachability.hpp).");
}
