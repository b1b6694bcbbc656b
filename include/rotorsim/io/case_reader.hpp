// Reading a case file (docs/case-format.md) into the resolved CaseSpec, and the small CSV table reader used
// for the table files a case refers to. yaml-cpp is seen by src/io/yaml_tree.cpp only.
#pragma once
#include <string>
#include <vector>

#include "rotorsim/core/errors.hpp"
#include "rotorsim/io/case_spec.hpp"
#include "rotorsim/io/csv_table.hpp"

namespace rotorsim {

/// Reads, validates and resolves the case file at `path`: defaults applied, units converted to SI (degrees to
/// radians, rpm to rad/s), sectional properties turned into 6x6 stiffness, compliance and mass matrices,
/// table files read. `set_overrides` are `key.path=value` strings (the CLI's `--set`), applied in order to
/// the YAML tree before validation; the value is parsed as a YAML scalar or flow collection. Throws
/// InputError on the first problem found: "FILE:LINE:COL: error: key.path: message (expected ...)", with FILE
/// `--set` for a problem in an override.
CaseSpec readCase(const std::string& path, const std::vector<std::string>& set_overrides = {});

/// As readCase, from YAML text. `file` names the text in messages, gives the default case name (its stem) and
/// the directory that relative table paths are resolved against; it need not exist.
CaseSpec readCaseText(const std::string& yaml_text, const std::string& file,
                      const std::vector<std::string>& set_overrides = {});

}  // namespace rotorsim
