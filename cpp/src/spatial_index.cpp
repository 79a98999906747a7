/// @file spatial_index.cpp
/// @brief Uniform-grid spatial hash (see spatial_index.hpp).
#include "uvswarm/spatial_index.hpp"

#include <algorithm>
#include <cmath>

#include "uvswarm/check.hpp"

namespace uvswarm {

SpatialGrid::SpatialGrid(double cell_m) : cell_m_(cell_m) { check_positive("cell_m", cell_m); }

std::int64_t SpatialGrid::cell_coord(double x_m) const {
  // Clamp before the cast: floor(1e300 / cell) does not fit an int64 (undefined behaviour,
  // and then cx ± 1 overflowed, so a query missed the point itself). Clamping is monotone,
  // so two points at most one cell apart stay at most one cell apart and no neighbour is lost;
  // ±2^53 leaves room for the ±1 of the 3x3 visit.
  constexpr double kMaxCell = 9007199254740992.0;  // 2^53
  const double c = std::floor(x_m / cell_m_);
  return static_cast<std::int64_t>(std::clamp(c, -kMaxCell, kMaxCell));
}

std::uint64_t SpatialGrid::slot_of(std::int64_t cx, std::int64_t cy) const {
  // Mix the two cell coordinates (large odd multipliers, then a splitmix64 finaliser).
  std::uint64_t h = static_cast<std::uint64_t>(cx) * 0x9E3779B97F4A7C15ULL ^
                    static_cast<std::uint64_t>(cy) * 0xC2B2AE3D27D4EB4FULL;
  h ^= h >> 31;
  h *= 0xBF58476D1CE4E5B9ULL;
  h ^= h >> 29;
  return h & mask_;
}

void SpatialGrid::build(const std::vector<Vec2>& p_m, const std::vector<std::uint8_t>& include) {
  UVSWARM_CHECK(include.empty() || include.size() == p_m.size(),
                "SpatialGrid::build: include has " << include.size() << " entries for "
                                                   << p_m.size() << " points");
  std::size_t n = 0;
  for (std::size_t k = 0; k < p_m.size(); ++k) {
    if (!include.empty() && !include[k]) continue;
    UVSWARM_CHECK(std::isfinite(p_m[k].x()) && std::isfinite(p_m[k].y()),
                  "SpatialGrid::build: point " << k << " is not finite");
    ++n;
  }
  std::uint64_t table = 16;
  while (table < 2 * n) table <<= 1;
  mask_ = table - 1;
  // Counting sort by slot: stable, so indices stay ascending within a slot.
  std::vector<std::uint64_t> slot(p_m.size(), 0);
  slot_begin_.assign(table + 1, 0);
  for (std::size_t k = 0; k < p_m.size(); ++k) {
    if (!include.empty() && !include[k]) continue;
    slot[k] = slot_of(cell_coord(p_m[k].x()), cell_coord(p_m[k].y()));
    ++slot_begin_[slot[k] + 1];
  }
  for (std::uint64_t s = 0; s < table; ++s) slot_begin_[s + 1] += slot_begin_[s];
  std::vector<std::uint32_t> fill(slot_begin_.begin(), slot_begin_.end() - 1);
  sorted_.assign(n, -1);
  p_sorted_.assign(n, Vec2::Zero());
  cx_sorted_.assign(n, 0);
  cy_sorted_.assign(n, 0);
  for (std::size_t k = 0; k < p_m.size(); ++k) {
    if (!include.empty() && !include[k]) continue;
    const std::uint32_t at = fill[slot[k]]++;
    sorted_[at] = static_cast<int>(k);
    p_sorted_[at] = p_m[k];
    cx_sorted_[at] = cell_coord(p_m[k].x());
    cy_sorted_[at] = cell_coord(p_m[k].y());
  }
}

void SpatialGrid::query(const Vec2& q_m, double radius_m, std::vector<int>& out,
                        int exclude) const {
  check_range("radius_m", radius_m, 0.0, cell_m_);
  check_finite("q_m.x", q_m.x());
  check_finite("q_m.y", q_m.y());
  out.clear();
  if (sorted_.empty()) return;
  const std::int64_t qx = cell_coord(q_m.x()), qy = cell_coord(q_m.y());
  const double r2 = radius_m * radius_m;
  for (std::int64_t cx = qx - 1; cx <= qx + 1; ++cx) {
    for (std::int64_t cy = qy - 1; cy <= qy + 1; ++cy) {
      const std::uint64_t s = slot_of(cx, cy);
      for (std::uint32_t at = slot_begin_[s]; at < slot_begin_[s + 1]; ++at) {
        // Another cell may share the hash slot: keep only points of cell (cx, cy), so no
        // point is reported twice.
        if (cx_sorted_[at] != cx || cy_sorted_[at] != cy) continue;
        if (sorted_[at] == exclude) continue;
        if ((p_sorted_[at] - q_m).squaredNorm() <= r2) out.push_back(sorted_[at]);
      }
    }
  }
  std::sort(out.begin(), out.end());
}

void brute_force_neighbours(const std::vector<Vec2>& p_m, const std::vector<std::uint8_t>& include,
                            const Vec2& q_m, double radius_m, std::vector<int>& out,
                            int exclude) {
  out.clear();
  for (std::size_t k = 0; k < p_m.size(); ++k) {
    if (!include.empty() && !include[k]) continue;
    if (static_cast<int>(k) == exclude) continue;
    if ((p_m[k] - q_m).squaredNorm() <= radius_m * radius_m) out.push_back(static_cast<int>(k));
  }
}

}  // namespace uvswarm
