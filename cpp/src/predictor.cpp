/// @file predictor.cpp
/// @brief Predictor names (predictor.hpp).
#include "uvswarm/predictor.hpp"

#include <sstream>
#include <stdexcept>

namespace uvswarm {

std::vector<std::string> predictor_names() { return {"ca", "ct", "imm", "intent"}; }

Predictor parse_predictor(const std::string& name) {
  const std::vector<std::string> names = predictor_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return Predictor(int(i));
  std::ostringstream os;
  os << "predictor = '" << name << "' (known:";
  for (std::size_t i = 0; i < names.size(); ++i) os << (i ? ", " : " ") << names[i];
  os << ")";
  throw std::invalid_argument(os.str());
}

TrackModel track_model_for(Predictor p) {
  switch (p) {
    case Predictor::CA: return TrackModel::CA;
    case Predictor::CT: return TrackModel::CT;
    default: return TrackModel::IMM;
  }
}

}  // namespace uvswarm
