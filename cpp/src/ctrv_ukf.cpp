/// @file ctrv_ukf.cpp
/// @brief The one instantiation of the polar CTRV unscented filter (ct_model.hpp): other units
/// (bindings, tests) link it instead of compiling the unscented transform again (README
/// "Install time"; one model per unit so that the two compile in parallel).
#include "uvswarm/ct_ukf_impl.hpp"

namespace uvswarm {

template class PolarTurnUkf<CtrvModel>;

}  // namespace uvswarm
