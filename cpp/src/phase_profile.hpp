#pragma once
/// @file phase_profile.hpp
/// @brief Optional per-phase timers of the simulator step (SimConfig::profile_phases, issue 10):
/// where a step's time goes (sensing, tracking, prediction, threat, planning, and the serial
/// parts), summed over drones into SimResult::counters as "prof_ns_<phase>".
///
/// Off by default: then every call is a branch on a bool and no clock is read, so the timers
/// cost nothing. On, each phase reads std::chrono::steady_clock twice (a vDSO call, tens of ns);
/// times are wall time of the thread that ran the phase, so on a loaded machine they include
/// preemption (bench/bench_sim.py runs them single-threaded and reports the load beside them).
#include <array>
#include <chrono>
#include <cstdint>

namespace uvswarm::detail {

enum Phase : int {
  kSensing = 0,  ///< neighbour query, UV channel draws, link state machines, message sends
  kTracking,     ///< range+bearing and state-message filter updates, drop_stale, estimates
  kPrediction,   ///< horizon predictions of the tracks
  kThreat,       ///< own prediction, closest approach, threat states, bookkeeping
  kPlanning,     ///< the planner's decision
  kBroadcast,    ///< serial: spatial grid and outgoing messages
  kMotion,       ///< phase 2: saturation, arc motion, arrivals
  kRecording,    ///< serial: samples and events into the record
  kContacts,     ///< serial: collision / near-miss monitor
  kPhaseCount
};

inline const char* phase_name(int p) {
  static const char* names[kPhaseCount] = {"sensing", "tracking", "prediction",
                                           "threat",  "planning", "broadcast",
                                           "motion",  "recording", "contacts"};
  return names[p];
}

/// Accumulated nanoseconds per phase (one per drone, or one for the serial parts).
struct PhaseTimes {
  std::array<std::uint64_t, kPhaseCount> ns{};
};

/// Times the scope from construction to stop() / destruction into times.ns[phase] when on.
class PhaseTimer {
 public:
  PhaseTimer(bool on, PhaseTimes& times, Phase phase) : on_(on), times_(times), phase_(phase) {
    if (on_) t0_ = std::chrono::steady_clock::now();
  }
  ~PhaseTimer() { stop(); }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;
  void stop() {
    if (!on_) return;
    const auto dt = std::chrono::steady_clock::now() - t0_;
    times_.ns[phase_] += static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(dt).count());
    on_ = false;
  }

 private:
  bool on_;
  PhaseTimes& times_;
  Phase phase_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace uvswarm::detail
