/// @file emergency_onset.cpp
/// @brief Emergency replanning at the onset of an Emergency (docs/algorithm.md §5.18).
#include "uvswarm/emergency_onset.hpp"

#include <algorithm>
#include <cmath>

#include "uvswarm/planner.hpp"

namespace uvswarm {

bool emergency_replan(const std::vector<NeighbourTrack>* neighbours, double t_s, double dt_s,
                      bool onset_only, EmergencyMemory& m) {
  std::vector<int> now;
  if (neighbours)
    for (const NeighbourTrack& nb : *neighbours)
      if (nb.threat == ThreatState::Emergency) now.push_back(nb.id);
  std::sort(now.begin(), now.end());
  const bool last_period = m.valid && std::abs(t_s - dt_s - m.t_s) <= 1e-6 * std::max(1.0, dt_s);
  bool replan = !now.empty();
  if (replan && onset_only && last_period)
    replan = !std::includes(m.ids.begin(), m.ids.end(), now.begin(), now.end());
  m.valid = true;
  m.t_s = t_s;
  m.ids = std::move(now);
  return replan;
}

}  // namespace uvswarm
