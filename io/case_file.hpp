#pragma once
// Reading a case file: YAML text -> a validated CaseConfig (io/case_config.hpp), with what the
// keys imply (shapes, time step, van der Waals cut-off, gas step) derived and checked. Every
// check on user input lives in case_file.cpp, so the solver can trust a CaseConfig.
// docs/case-file.md lists the keys, their units, defaults and allowed ranges.
#include <stdexcept>
#include <string>

#include "io/case_config.hpp"

namespace fluidize {

// what() is "<source>: <key path>: <reason>", e.g.
//   "case.yaml: particles[1].aspect_ratio: must be between 0.1 and 10, got 12"
// YAML syntax errors name the place as "line L, column C" instead of a key path.
class CaseFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses and validates a case; source_name only labels the messages. Keeps the text in
// source_text. Throws CaseFileError on the first problem found.
CaseConfig parse_case(const std::string& yaml_text, const std::string& source_name);

// The checks across keys and the derivation, for a CaseConfig built in code (parse_case runs them).
void complete_case(CaseConfig& config, const std::string& source_name);

// The case file's word for a choice (summary.json names the choices as the case gives them).
std::string choice_name(ContactNormal v);
std::string choice_name(DragLaw v);
std::string choice_name(GasStart v);
std::string choice_name(GasTurbulence v);

// Reads the file at path (a missing or unreadable file is a CaseFileError) and parses it.
// An empty name is replaced by the file name without its directory and extension.
CaseConfig load_case_file(const std::string& path);

}  // namespace fluidize
