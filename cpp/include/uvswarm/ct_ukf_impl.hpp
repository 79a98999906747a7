#pragma once
/// @file ct_ukf_impl.hpp
/// @brief Member definitions of PolarTurnUkf (ct_model.hpp). Included only by
/// cpp/src/ct_ukf.cpp, which instantiates the CTRV and CTRA filters once for the library.
#include <cmath>

#include "uvswarm/ct_model.hpp"

namespace uvswarm {

template <class Model>
PolarTurnUkf<Model>::PolarTurnUkf(const VecN& x0, const MatN& P0, double q_acc, double q_yaw,
                                  const SigmaPointParams& sp)
    : ukf_(x0, P0, sp), q_acc_(q_acc), q_yaw_(q_yaw) {
  check_positive("q_acc", q_acc);
  check_positive("q_yaw", q_yaw);
  wrap_heading();
}

template <class Model>
void PolarTurnUkf<Model>::set_state(const VecN& x, const MatN& P) {
  ukf_.set_state(x, P);
  wrap_heading();
}

template <class Model>
typename PolarTurnUkf<Model>::MatN PolarTurnUkf<Model>::Q(double dt_s) const {
  return Model::Q(ukf_.x(), dt_s, q_acc_, q_yaw_);
}

template <class Model>
void PolarTurnUkf<Model>::predict(double dt_s) {
  check_nonnegative("dt_s", dt_s);
  if (dt_s == 0.0) return;
  ukf_.predict([dt_s](const VecN& x) { return Model::fx(x, dt_s); }, Q(dt_s), Hooks{}, true);
}

template <class Model>
double PolarTurnUkf<Model>::update_position(const Vec2& z, const Mat2& R) {
  return after(ukf_.update(z, R, PositionModel<2>{}));
}

template <class Model>
double PolarTurnUkf<Model>::update_state(const Eigen::Vector4d& z, const Eigen::Matrix4d& R) {
  return after(ukf_.update(z, R, PolarStateModel{}));
}

template <class Model>
double PolarTurnUkf<Model>::update_range_bearing(const Vec2& z, const Mat2& R,
                                                 const Vec2& observer_m) {
  check_all_finite("observer_m", observer_m);
  return after(ukf_.update(z, R, RangeBearingModel<2>{observer_m}));
}

template <class Model>
void PolarTurnUkf<Model>::wrap_heading() {
  if (std::abs(ukf_.x()(Model::kHeading)) <= kPi) return;
  VecN x = ukf_.x();
  x(Model::kHeading) = wrap_angle(x(Model::kHeading));
  ukf_.set_state(x, ukf_.P());
}

}  // namespace uvswarm
