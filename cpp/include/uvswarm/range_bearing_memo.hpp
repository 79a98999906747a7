#pragma once
/// @file range_bearing_memo.hpp
/// @brief RangeBearingModel<2> (measurement_models.hpp) with the values of repeated sigma
/// points reused (issue 10, sixth pass; docs/algorithm.md "Performance, sixth pass").
///
/// The sigma points are x0 and x0 +- L_c, L the lower Cholesky factor of (n + lambda) P, so
/// L_c has zero position entries for every column c >= 2: 10 of the 15 points of a 7-state
/// filter sit at the centre's position bit for bit, and h (a norm and an atan2) and the
/// circular mean's sine and cosine of their bearings are the centre's numbers. This model
/// computes them once: h remembers its first point (the UKF evaluates the centre first) and
/// returns that result for any later point whose position has the same bits; mean computes
/// the sine and cosine once for every bearing with the centre bearing's bits. The arithmetic,
/// its order and the values are RangeBearingModel<2>'s, so the update is bitwise the same
/// (cpp/tests/test_range_bearing_memo.cpp compares the two UKF updates with memcmp).
#include <cstring>

#include "uvswarm/measurement_models.hpp"

namespace uvswarm {

struct RangeBearingMemo2 {
  static constexpr int kM = 2;
  using VecM = Vec2;
  RangeBearingModel<2> base;
  mutable bool have_ = false;  ///< first evaluated point remembered
  mutable double key_[2] = {0.0, 0.0};
  mutable VecM z_key_ = VecM::Zero();

  explicit RangeBearingMemo2(const Vec2& observer_m) : base{observer_m} {}

  template <class VecN>
  VecM h(const VecN& x) const {
    const double p[2] = {x(0), x(1)};
    if (have_ && std::memcmp(p, key_, sizeof p) == 0) return z_key_;
    const VecM z = base.h(x);
    if (!have_) {
      std::memcpy(key_, p, sizeof p);
      z_key_ = z;
      have_ = true;
    }
    return z;
  }
  static VecM residual(const VecM& a, const VecM& b) {
    return RangeBearingModel<2>::residual(a, b);
  }
  /// RangeBearingModel<2>::mean with the sine and cosine of the first bearing reused for
  /// every bearing of the same bits.
  template <class Sig, class W>
  static VecM mean(const Sig& Z, const W& wm) {
    VecM m = Z * wm;
    const double b0 = Z(1, 0);
    const double s0 = std::sin(b0), c0 = std::cos(b0);
    double s = 0.0, c = 0.0;
    for (int i = 0; i < Z.cols(); ++i) {
      const double bi = Z(1, i);
      if (std::memcmp(&bi, &b0, sizeof bi) == 0) {
        s += wm(i) * s0;
        c += wm(i) * c0;
      } else {
        s += wm(i) * std::sin(bi);
        c += wm(i) * std::cos(bi);
      }
    }
    m(1) = std::atan2(s, c);
    return m;
  }
};

}  // namespace uvswarm
