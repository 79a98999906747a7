#pragma once
/// @file emergency_onset.hpp
/// @brief UAVF's "Emergency → immediate replanning" (seed; docs/algorithm.md §5.2) applied at the
/// onset of an Emergency, not at every decision while it lasts (docs §5.18, issue 13).
///
/// The seed: a neighbour predicted in the warning zone "triggers immediate local path
/// replanning". §5.2 reads it as: drop the binary-histogram hysteresis and the smoothness
/// reference (previous direction, previous command) so the drone may swerve at once. Applied at
/// every decision of a long Emergency (a crossing whose predicted closest approach stays within
/// R1 for 4 s), it removed the hysteresis for the whole encounter: blocked sectors and the
/// direction reference flickered with the track noise and the turn rate chattered. Here the
/// replanning is triggered when a neighbour *becomes* Emergency (it was not at the previous
/// decision, one control period ago); afterwards the plan it produced is kept by the usual
/// hysteresis, commitment and smoothness rules. Every safety check is unchanged.
#include <vector>

namespace uvswarm {

struct NeighbourTrack;

/// The neighbours in Emergency at the previous decision.
struct EmergencyMemory {
  bool valid = false;
  double t_s = 0.0;           ///< time of the previous decision [s]
  std::vector<int> ids;       ///< sorted ids of the neighbours in Emergency then
};

/// True when some neighbour is in Emergency now and was not at the previous decision (or the
/// previous decision is not the last period's, or there was none). Updates m to this decision.
/// With onset_only false: true whenever some neighbour is in Emergency (the §5.2 behaviour).
bool emergency_replan(const std::vector<NeighbourTrack>* neighbours, double t_s, double dt_s,
                      bool onset_only, EmergencyMemory& m);

}  // namespace uvswarm
