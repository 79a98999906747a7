#pragma once
/// @file ca_ukf_impl.hpp
/// @brief Member definitions of CaUkf (ca_model.hpp). Included only by cpp/src/ca_ukf2.cpp and
/// ca_ukf3.cpp, which instantiate CaUkf<2> and CaUkf<3> once for the whole library.
#include "uvswarm/ca_model.hpp"

namespace uvswarm {

template <int D>
CaUkf<D>::CaUkf(const VecN& x0, const MatN& P0, double q_jerk, double dt_s,
                const SigmaPointParams& sp)
    : ukf_(x0, P0, sp), q_jerk_(q_jerk), dt_s_(dt_s) {
  check_positive("q_jerk", q_jerk);
  check_positive("dt_s", dt_s);
}

template <int D>
void CaUkf<D>::set_state(const VecN& x, const MatN& P) {
  ukf_.set_state(x, P);
}

template <int D>
void CaUkf<D>::predict(double dt_s) {
  check_nonnegative("dt_s", dt_s);
  if (dt_s == 0.0) return;
  ukf_.predict([dt_s](const VecN& x) { return Model::fx(x, dt_s); }, Model::Q(dt_s, q_jerk_),
               LinearHooks{}, /*Q_known_psd=*/true);
}

template <int D>
double CaUkf<D>::update_position(const VecD& z_m, const MatD& R) {
  return ukf_.update(z_m, R, PositionModel<D>{});
}

template <int D>
double CaUkf<D>::update_state(const Vec2D& z, const Mat2D& R) {
  return ukf_.update(z, R, StateModel<D>{});
}

template <int D>
double CaUkf<D>::update_range_bearing(const VecD& z, const MatD& R, const VecD& observer_m) {
  check_all_finite("observer_m", observer_m);
  return ukf_.update(z, R, RangeBearingModel<D>{observer_m});
}

template <int D>
double CaUkf<D>::update_range(double range_m, double range_var_m2, const VecD& observer_m) {
  check_all_finite("observer_m", observer_m);
  check_finite("range_m", range_m);
  check_positive("range_var_m2", range_var_m2);
  return ukf_.update(Eigen::Matrix<double, 1, 1>(range_m),
                     Eigen::Matrix<double, 1, 1>(range_var_m2), RangeModel<D>{{}, observer_m});
}

}  // namespace uvswarm
