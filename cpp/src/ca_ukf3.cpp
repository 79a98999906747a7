/// @file ca_ukf3.cpp
/// @brief The one instantiation of the 3D constant-acceleration unscented filter
/// (ca_model.hpp): the track manager, bindings and tests link it instead of compiling the
/// unscented transform again (README "Install time"; one dimension per unit so that the two
/// compile in parallel).
#include "uvswarm/ca_ukf_impl.hpp"

namespace uvswarm {

template class CaUkf<3>;

}  // namespace uvswarm
