#pragma once
/// @file predictor.hpp
/// @brief The per-run choice of neighbour predictor: "ca" (constant-acceleration UKF),
/// "ct" (coordinated-turn UKF), "imm" (CA + CT IMM), "intent" (the announced primitive while
/// fresh, else the IMM track). docs/algorithm.md section 4.5.
#include <string>
#include <vector>

#include "uvswarm/imm_state.hpp"

namespace uvswarm {

enum class Predictor { CA = 0, CT = 1, IMM = 2, Intent = 3 };

/// Throws std::invalid_argument "predictor = 'x' (known: ca, ct, imm, intent)".
Predictor parse_predictor(const std::string& name);
std::vector<std::string> predictor_names();
/// The track model a predictor runs (intent falls back to the IMM track).
TrackModel track_model_for(Predictor p);

}  // namespace uvswarm
