/// @file bind_orca.cpp
/// @brief Bindings for orca.hpp: one agent's ORCA velocity (oracle-tested against RVO2).
#include <vector>

#include "bind_util.hpp"
#include "uvswarm/orca.hpp"

namespace py = pybind11;
using namespace uvswarm;
using uvswarm_py::DArray;

namespace {

std::vector<OrcaNeighbour> neighbours(const DArray& p, const DArray& v, const DArray& r,
                                      const char* what) {
  const std::vector<Vec2> P = uvswarm_py::to_points(p, what);
  const std::vector<Vec2> V = uvswarm_py::to_points(v, what);
  if (V.size() != P.size() || r.ndim() != 1 || std::size_t(r.shape(0)) != P.size())
    throw std::invalid_argument(std::string(what) + ": positions (n, 2), velocities (n, 2) and "
                                "radii (n,) must have the same n");
  std::vector<OrcaNeighbour> out(P.size());
  auto rr = r.unchecked<1>();
  for (std::size_t i = 0; i < P.size(); ++i) out[i] = {P[i], V[i], rr(py::ssize_t(i))};
  return out;
}

}  // namespace

void bind_orca(py::module_& m) {
  m.def(
      "orca_velocity",
      [](const Vec2& p, const Vec2& v, double radius, const Vec2& v_pref, const DArray& nb_p,
         const DArray& nb_v, const DArray& nb_r, double neighbor_dist_m, int max_neighbors,
         double time_horizon_s, double time_horizon_obst_s, double max_speed_mps, double dt_s,
         const DArray& disc_p, const DArray& disc_r) {
        OrcaAgentParams P;
        P.neighbor_dist_m = neighbor_dist_m;
        P.max_neighbors = max_neighbors;
        P.time_horizon_s = time_horizon_s;
        P.time_horizon_obst_s = time_horizon_obst_s;
        P.max_speed_mps = max_speed_mps;
        const auto agents = neighbours(nb_p, nb_v, nb_r, "agents");
        DArray zero_v(std::vector<py::ssize_t>{disc_p.ndim() == 2 ? disc_p.shape(0) : 0, 2});
        std::fill(zero_v.mutable_data(), zero_v.mutable_data() + zero_v.size(), 0.0);
        const auto discs = neighbours(disc_p, zero_v, disc_r, "static discs");
        py::gil_scoped_release release;
        return Vec2(orca_velocity(p, v, radius, v_pref, agents, discs, P, dt_s));
      },
      py::arg("p_m"), py::arg("v_mps"), py::arg("radius_m"), py::arg("v_pref_mps"),
      py::arg("agents_p_m"), py::arg("agents_v_mps"), py::arg("agents_radius_m"),
      py::arg("neighbor_dist_m") = 60.0, py::arg("max_neighbors") = 10,
      py::arg("time_horizon_s") = 5.0, py::arg("time_horizon_obst_s") = 3.0,
      py::arg("max_speed_mps") = 10.0, py::arg("dt_s") = 0.1,
      py::arg("discs_p_m") = DArray(std::vector<py::ssize_t>{0, 2}),
      py::arg("discs_radius_m") = DArray(std::vector<py::ssize_t>{0}),
      "New holonomic ORCA velocity of one agent (van den Berg et al. 2011): agents' half-planes\n"
      "(reciprocal, the max_neighbors nearest within neighbor_dist_m), static discs' (full\n"
      "responsibility), 2D linear program towards v_pref, 3D fallback when infeasible.");
}
