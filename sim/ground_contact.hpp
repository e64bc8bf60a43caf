#pragma once
// Landing gear on the floor (z = 0): a spring-damper per foot, pushing only, with regularised
// Coulomb friction (viscous below the friction cone, clipped to mu N).
#include "description/vehicle_params.hpp"
#include "sim/rigid_body.hpp"

namespace dronebee::sim {

/// Wrench (body axes, about the origin) of the floor on the feet in state `s`.
Wrench groundWrench(const description::GroundContactParams& params, const BodyState& s);

/// True when any foot touches the floor.
bool onGround(const description::GroundContactParams& params, const BodyState& s);

}  // namespace dronebee::sim
