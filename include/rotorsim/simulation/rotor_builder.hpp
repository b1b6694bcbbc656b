// Builds the structural rotor of a case: hinge geometry and axes (CONVENTIONS.md signs), the pitch horn,
// link and swashplate drive, and one BeamSystem per blade at ψ_m = ψ + 2π(m−1)/N in a MultiBladeSystem.
#pragma once
#include <memory>

#include "rotorsim/assembly/multi_blade_system.hpp"
#include "rotorsim/simulation/rotor_model.hpp"

namespace rotorsim {

/// The articulated root from the case's hinges and control system (precone applied).
ArticulatedRoot makeArticulatedRoot(const RotorSpec& r, const BeamModel& model);
/// All blades of the case at spin rate `omega` (the case's spin-up function still multiplies it).
std::unique_ptr<MultiBladeSystem> makeRotor(const RotorModel& model, double omega);

}  // namespace rotorsim
