/// @file obstacle_reach.cpp
/// @brief Arc-length resampling of a roll-out continued straight (obstacle_reach.hpp).
#include "uvswarm/obstacle_reach.hpp"

#include <cmath>
#include <vector>

#include "uvswarm/liveness.hpp"
#include "uvswarm/sweep.hpp"

namespace uvswarm {

void reach_path(const Vec2* p, int n_p, double dir_rad, double step_m, int n, Vec2* q) {
  if (n <= 0 || n_p <= 0) return;
  const Vec2 u(std::cos(dir_rad), std::sin(dir_rad));
  int seg = 0;          // current polyline segment (seg, seg + 1)
  double s_seg = 0.0;   // arc length at p[seg]
  for (int k = 0; k < n; ++k) {
    const double s = step_m * double(k);
    // advance to the segment containing s (or past the polyline's end)
    while (seg + 1 < n_p) {
      const double len = (p[seg + 1] - p[seg]).norm();
      if (s <= s_seg + len && len > 0.0) break;
      if (s <= s_seg + len) {  // zero-length segment at s: skip it
        ++seg;
        continue;
      }
      s_seg += len;
      ++seg;
    }
    if (seg + 1 < n_p) {
      const Vec2 e = p[seg + 1] - p[seg];
      q[k] = p[seg] + ((s - s_seg) / e.norm()) * e;
    } else {
      q[k] = p[n_p - 1] + (s - s_seg) * u;
    }
  }
}

double reach_obstacle_contact(const Vec2* p, int n, double dir_rad, double v_cand_mps,
                              double v_ref_mps, double dt_s, double r_m,
                              const Obstacles& obstacles, const Vec2& goal_m, double goal_tol_m) {
  if (n < 2 || obstacles.empty() || !(v_cand_mps < v_ref_mps)) return HUGE_VAL;
  SampledPath q{0.0, dt_s, std::vector<Vec2>(static_cast<std::size_t>(n))};
  reach_path(p, n, dir_rad, v_ref_mps * dt_s, n, q.p_m.data());
  const auto t = first_obstacle_contact_time(q, r_m, obstacles);
  if (!t) return HUGE_VAL;
  const int k_arr = arrival_sample(q.p_m.data(), n, goal_m, goal_tol_m);
  return k_arr < n && *t >= double(k_arr) * dt_s ? HUGE_VAL : *t;
}

}  // namespace uvswarm
