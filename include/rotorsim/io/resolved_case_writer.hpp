// Echo of the resolved case (CaseSpec, all SI) as YAML text, for run.yaml's `input:` section.
#pragma once
#include <ostream>
#include <string>

#include "rotorsim/io/case_spec.hpp"

namespace rotorsim {

/// Writes `spec` as the content of a YAML mapping: every line indented by `indent` spaces (the caller writes
/// the `input:` line itself). Every field of the CaseSpec is written, whatever the analysis type (the keys:
/// docs/case-format.md, "The resolved input in run.yaml"). Values are in SI with the unit in the key name
/// (angles in rad: twist_rad, phase_rad, precone_rad, collective_rad, psi_rad); 6x6 matrices are lists of 6
/// rows. Doubles are written with the shortest text that
/// reads back as the same double (so no precision is lost; fixed notation for 1e-5 <= |v| < 1e16, else
/// scientific), always with a '.' so that YAML 1.1 readers also see a float.
void writeResolvedCase(std::ostream& os, const CaseSpec& spec, int indent = 2);

/// The text writeResolvedCase uses for one double (e.g. "0.001", "1000000.0", "1.0e+20", "10.0", ".inf").
std::string yamlDouble(double v);

}  // namespace rotorsim
