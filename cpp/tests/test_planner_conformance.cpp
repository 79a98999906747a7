/// @file test_planner_conformance.cpp
/// @brief One conformance suite run against every planner (OMPL-style): free-space goal
/// reaching in closed loop with the seed's G_B, a head-on encounter between two drones running
/// the same planner on constant-acceleration predictions and fence threat states (no
/// collision, both arrive), determinism, limits respected, clear errors on bad input.
#include <algorithm>
#include <functional>
#include <iostream>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "check_test.hpp"
#include "uvswarm/fence.hpp"
#include "uvswarm/planner.hpp"
#include "uvswarm/prediction.hpp"

using namespace uvswarm;

namespace {

struct Agent {
  DroneState s;
  Vec2 goal;
  PlannerMemory mem;
  Vec2 v_prev{0.0, 0.0};
  std::vector<ThreatState> threat;  // per other agent
  bool arrived = false;
};

struct RunResult {
  double min_sep_m = HUGE_VAL;
  double t_end_s = 0.0;
  bool all_arrived = false;
  bool limits_ok = true;
  int statuses_not_ok = 0;
};

/// Minimum distance between two points moving linearly over one step.
double segment_min_distance(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  const Vec2 d0 = a0 - b0, dd = (a1 - b1) - d0;
  const double den = dd.squaredNorm();
  const double t = den > 0 ? std::clamp(-d0.dot(dd) / den, 0.0, 1.0) : 0.0;
  return (d0 + t * dd).norm();
}

RunResult run(const Planner& planner, std::vector<Agent>& agents, double t_max_s,
              const Obstacles* obs = nullptr) {
  const double dt = 0.1, radius = 0.5, horizon = 3.0;
  const KinematicLimits lim;
  const ZoneRadii zones;
  const ThreatParams tp;
  RunResult r;
  for (auto& a : agents) a.threat.assign(agents.size(), ThreatState::Safe);
  double t = 0.0;
  for (; t < t_max_s; t += dt) {
    std::vector<std::pair<double, double>> cmd(agents.size());
    for (std::size_t i = 0; i < agents.size(); ++i) {
      Agent& a = agents[i];
      const Vec2 acc_i = (a.s.velocity() - a.v_prev) / dt;
      const PredictedTrajectory self_pred =
          extrapolate_constant_acceleration(a.s.p_m, a.s.velocity(), acc_i, t, horizon, dt);
      std::vector<NeighbourTrack> nbs;
      for (std::size_t j = 0; j < agents.size(); ++j) {
        if (j == i) continue;
        const Agent& b = agents[j];
        NeighbourTrack nb;
        nb.id = int(j);
        nb.p_m = b.s.p_m;
        nb.v_mps = b.s.velocity();
        nb.a_mps2 = (b.s.velocity() - b.v_prev) / dt;
        nb.radius_m = radius;
        nb.prediction = extrapolate_constant_acceleration(nb.p_m, nb.v_mps, nb.a_mps2, t, horizon, dt);
        const ClosestApproach ca = closest_approach(self_pred, nb.prediction);
        a.threat[j] = assess_threat(ca, zones, tp, a.threat[j]);
        nb.threat = a.threat[j];
        nbs.push_back(nb);
      }
      PlanInput in;
      in.t_s = t;
      in.dt_s = dt;
      in.self = a.s;
      in.radius_m = radius;
      in.goal_m = a.goal;
      in.neighbours = &nbs;
      in.obstacles = obs;
      in.limits = lim;
      const PlanOutput out = planner.plan(in, a.mem);
      cmd[i] = {out.v_cmd_mps, out.omega_cmd_radps};
      const bool ok = out.v_cmd_mps >= lim.v_min_mps - 1e-12 && out.v_cmd_mps <= lim.v_max_mps + 1e-12 &&
                      std::abs(out.omega_cmd_radps) <= lim.omega_max_radps + 1e-12 &&
                      out.v_cmd_mps - a.s.v_mps <= lim.a_max_mps2 * dt + 1e-9 &&
                      out.v_cmd_mps - a.s.v_mps >= lim.a_min_mps2 * dt - 1e-9;
      r.limits_ok = r.limits_ok && ok;
      if (out.status == PlanStatus::NoFeasibleCandidate || out.status == PlanStatus::EmergencyStop)
        ++r.statuses_not_ok;
      if (out.status == PlanStatus::GoalReached) a.arrived = true;
    }
    // Two-phase: apply all commands after every drone planned from the same snapshot.
    std::vector<Vec2> p_old;
    for (auto& a : agents) p_old.push_back(a.s.p_m);
    for (std::size_t i = 0; i < agents.size(); ++i) {
      Agent& a = agents[i];
      a.v_prev = a.s.velocity();
      a.s = arc_step(a.s, cmd[i].first, cmd[i].second, dt);
      a.s.v_mps = cmd[i].first;
      a.s.omega_radps = cmd[i].second;
    }
    for (std::size_t i = 0; i < agents.size(); ++i)
      for (std::size_t j = i + 1; j < agents.size(); ++j)
        r.min_sep_m = std::min(r.min_sep_m, segment_min_distance(p_old[i], agents[i].s.p_m,
                                                                 p_old[j], agents[j].s.p_m));
    bool all = true;
    for (auto& a : agents) all = all && a.arrived && a.s.v_mps < 1e-9;
    if (all) {
      r.all_arrived = true;
      break;
    }
  }
  r.t_end_s = t;
  return r;
}

Agent make_agent(Vec2 p, double heading, Vec2 goal) {
  Agent a;
  a.s.p_m = p;
  a.s.heading_rad = heading;
  a.goal = goal;
  return a;
}

void setup_agents(const Planner& planner, std::vector<Agent>& agents) {
  for (auto& a : agents) {
    SetupInput si;
    si.start_m = a.s.p_m;
    si.goal_m = a.goal;
    planner.setup(si, a.mem);
  }
}

bool has_param(const Planner& pl, const std::string& name) {
  for (const ParamInfo& p : pl.params())
    if (p.name == name) return true;
  return false;
}

bool throws_naming(const std::function<void()>& f, const std::string& field) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).find(field) != std::string::npos) return true;
    std::cerr << "  message lacks '" << field << "': " << e.what() << "\n";
    return false;
  } catch (...) {
    return false;
  }
  return false;
}

void free_space(const Planner& pl) {
  std::vector<Agent> ag = {make_agent({0, 0}, kPi / 2, {60, 40})};
  setup_agents(pl, ag);
  const RunResult r = run(pl, ag, 60.0);
  EXPECT_TRUE(r.all_arrived);
  EXPECT_TRUE((ag[0].s.p_m - ag[0].goal).norm() <= 1.5);
  EXPECT_TRUE(r.limits_ok);
  EXPECT_TRUE(r.statuses_not_ok == 0);
  // Reasonable path: arrives in well under twice the straight-line time at cruise speed.
  EXPECT_TRUE(r.t_end_s < 2.0 * 72.2 / 8.0 + 5.0);
  std::cout << "  " << pl.name() << " free space: arrived at t = " << r.t_end_s << " s\n";
}

void head_on(const Planner& pl, double lateral_offset_m) {
  std::vector<Agent> ag = {make_agent({0, -40}, kPi / 2, {lateral_offset_m, 40}),
                           make_agent({lateral_offset_m, 40}, -kPi / 2, {0, -40})};
  setup_agents(pl, ag);
  const RunResult r = run(pl, ag, 60.0);
  std::cout << "  " << pl.name() << " head-on (offset " << lateral_offset_m
            << " m): min separation " << r.min_sep_m << " m, end t = " << r.t_end_s << " s\n";
  EXPECT_TRUE(r.min_sep_m > 1.0);  // bodies of radius 0.5 never touch
  EXPECT_TRUE(r.all_arrived);
  EXPECT_TRUE(r.limits_ok);
}

PlanInput sample_input(std::vector<NeighbourTrack>& nbs, Obstacles& obs) {
  PlanInput in;
  in.t_s = 1.0;
  in.self.p_m = {0, 0};
  in.self.heading_rad = 0.3;
  in.self.v_mps = 5.0;
  in.goal_m = {50, 10};
  NeighbourTrack nb;
  nb.p_m = {12, 2};
  nb.v_mps = {-4, 0};
  nb.radius_m = 0.5;
  nb.prediction = extrapolate_constant_acceleration(nb.p_m, nb.v_mps, {0, 0}, 1.0, 3.0, 0.1);
  nb.threat = ThreatState::PotentialDanger;
  nbs = {nb};
  obs.circles = {{{20, -4}, 2.0}};
  in.neighbours = &nbs;
  in.obstacles = &obs;
  return in;
}

void determinism(const Planner& pl) {
  std::vector<NeighbourTrack> nbs;
  Obstacles obs;
  const PlanInput in = sample_input(nbs, obs);
  PlannerMemory m1, m2;
  const PlanOutput a = pl.plan(in, m1);
  const PlanOutput b = pl.plan(in, m2);
  EXPECT_TRUE(a.v_cmd_mps == b.v_cmd_mps && a.omega_cmd_radps == b.omega_cmd_radps);
  EXPECT_TRUE(a.status == b.status && a.diag.histogram == b.diag.histogram);
  EXPECT_TRUE(a.diag.blocked == b.diag.blocked && m1.prev_binary == m2.prev_binary);
  EXPECT_TRUE(m1.prev_direction_rad == m2.prev_direction_rad);
  if (has_param(pl, "n_sectors"))  // histogram planners; ORCA has none
    EXPECT_TRUE(int(a.diag.histogram.size()) == int(pl.get_param("n_sectors")));
}

void bad_input(const Planner& pl) {
  std::vector<NeighbourTrack> nbs;
  Obstacles obs;
  const PlanInput good = sample_input(nbs, obs);
  PlannerMemory mem;
  EXPECT_TRUE(throws_naming([&] { PlanInput in = good; in.self.heading_rad = NAN; pl.plan(in, mem); },
                            "heading_rad"));
  EXPECT_TRUE(throws_naming([&] { PlanInput in = good; in.self.p_m.x() = NAN; pl.plan(in, mem); },
                            "self.p_m"));
  EXPECT_TRUE(throws_naming([&] { PlanInput in = good; in.radius_m = -1; pl.plan(in, mem); },
                            "radius_m"));
  EXPECT_TRUE(throws_naming([&] { PlanInput in = good; in.limits.v_min_mps = 11; pl.plan(in, mem); },
                            "v_m"));
  EXPECT_TRUE(throws_naming([&] { PlanInput in = good; in.dt_s = 0; pl.plan(in, mem); }, "dt_s"));
  EXPECT_TRUE(throws_naming(
      [&] {
        std::vector<NeighbourTrack> bad = nbs;
        bad[0].radius_m = -0.1;
        PlanInput in = good;
        in.neighbours = &bad;
        pl.plan(in, mem);
      },
      "neighbour.radius_m"));
  EXPECT_TRUE(throws_naming(
      [&] {
        std::vector<NeighbourTrack> bad = nbs;
        bad[0].prediction.mean_m[3].y() = NAN;
        PlanInput in = good;
        in.neighbours = &bad;
        pl.plan(in, mem);
      },
      "prediction.mean_m"));
  EXPECT_TRUE(throws_naming(
      [&] {
        Obstacles o = obs;
        o.circles[0].radius_m = -2;
        PlanInput in = good;
        in.obstacles = &o;
        pl.plan(in, mem);
      },
      "radius"));
  // Parameters: unknown name, out of range, NaN, non-integer for an integer parameter (the
  // sector count, or ORCA's neighbour count); values stay unchanged.
  std::unique_ptr<Planner> p = make_planner(pl.name());
  const std::string ip = has_param(*p, "n_sectors") ? "n_sectors" : "max_neighbors";
  const double n0 = p->get_param(ip);
  EXPECT_TRUE(throws_naming([&] { p->set_param("no_such_param", 1); }, "no_such_param"));
  EXPECT_TRUE(throws_naming([&] { p->set_param(ip, 0); }, ip));
  EXPECT_TRUE(throws_naming([&] { p->set_param(ip, 36.5); }, ip));
  EXPECT_TRUE(throws_naming([&] { p->set_param("safety_margin_m", -1); }, "safety_margin_m"));
  EXPECT_TRUE(throws_naming([&] { p->set_param("safety_margin_m", NAN); }, "safety_margin_m"));
  if (has_param(*p, "mu1"))  // weighted-cost planners: mu1 must dominate
    EXPECT_TRUE(throws_naming([&] { p->set_param("mu1", 1.0); }, "mu1"));
  EXPECT_TRUE(p->get_param(ip) == n0);
  p->set_param(ip, 90);
  EXPECT_TRUE(p->get_param(ip) == 90);
  for (const ParamInfo& info : p->params()) {
    EXPECT_TRUE(info.min <= info.value && info.value <= info.max);
    EXPECT_TRUE(!info.doc.empty());
  }
}

/// plan() is const: many threads, each with its own memory, reproduce the sequential results.
void thread_safety(const Planner& pl) {
  std::vector<std::vector<NeighbourTrack>> nbs(6);
  std::vector<Obstacles> obs(6);
  std::vector<PlanInput> ins;
  for (int i = 0; i < 6; ++i) {
    PlanInput in = sample_input(nbs[std::size_t(i)], obs[std::size_t(i)]);
    in.self.heading_rad = -1.0 + 0.4 * i;
    in.neighbours = &nbs[std::size_t(i)];
    in.obstacles = &obs[std::size_t(i)];
    ins.push_back(in);
  }
  std::vector<PlanOutput> ref;
  for (const PlanInput& in : ins) {
    PlannerMemory m;
    ref.push_back(pl.plan(in, m));
  }
  std::vector<int> mismatches(4, 0);
  std::vector<std::thread> th;
  for (int t = 0; t < 4; ++t)
    th.emplace_back([&, t] {
      for (int rep = 0; rep < 25; ++rep)
        for (std::size_t i = 0; i < ins.size(); ++i) {
          PlannerMemory m;
          const PlanOutput o = pl.plan(ins[i], m);
          mismatches[std::size_t(t)] += o.v_cmd_mps != ref[i].v_cmd_mps ||
                                        o.omega_cmd_radps != ref[i].omega_cmd_radps;
        }
    });
  for (auto& x : th) x.join();
  for (int m : mismatches) EXPECT_TRUE(m == 0);
}

/// UAVF beyond the contract: N drones on a circle swap to the antipodes (all meet in the
/// centre). Measured: no contact and all arrive up to N = 12 on a 40 m circle; the baselines
/// touch from N = 6 on (reported, not asserted: they are baselines).
void swarm_swap(const Planner& pl, int N, bool assert_safe) {
  std::vector<Agent> ag;
  for (int i = 0; i < N; ++i) {
    const double a = kTwoPi * i / N + 0.01 * i;
    const Vec2 p = 40.0 * Vec2(std::cos(a), std::sin(a));
    ag.push_back(make_agent(p, kPi / 2, -p));
  }
  setup_agents(pl, ag);
  const RunResult r = run(pl, ag, 90.0);
  std::cout << "  " << pl.name() << " antipodal swap N = " << N << ": min separation "
            << r.min_sep_m << " m, all arrived " << r.all_arrived << " at t = " << r.t_end_s
            << " s\n";
  EXPECT_TRUE(r.limits_ok);
  if (assert_safe) {
    EXPECT_TRUE(r.min_sep_m > 1.0);
    EXPECT_TRUE(r.all_arrived);
  }
}

}  // namespace

int main() {
  EXPECT_TRUE(planner_names().size() == 4);
  EXPECT_THROWS(make_planner("vfh"), std::invalid_argument);
  for (const std::string& name : planner_names()) {
    std::cout << "planner " << name << "\n";
    std::unique_ptr<Planner> pl = make_planner(name);
    EXPECT_TRUE(pl->name() == name);
    free_space(*pl);
    head_on(*pl, 0.0);
    head_on(*pl, 0.3);
    determinism(*pl);
    thread_safety(*pl);
    bad_input(*pl);
    swarm_swap(*pl, 8, name == "uavf");
  }
  return uvswarm_test::report("test_planner_conformance");
}
