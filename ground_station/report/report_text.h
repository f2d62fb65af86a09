// Text formatting shared by the report's writers (CSV, HTML, console): one
// spelling of a number, a missing value and a robot kind in every file.
#pragma once

#include <optional>
#include <string>

#include "analysis/trial_analysis.h"

namespace swarm::report {

// Shortest exact text of a double; empty for non-finite (CSV: empty = missing).
std::string Num(double v);
std::string Num(const std::optional<double>& v);

// `v` times `mul` through printf's `fmt` (one conversion); "n/a" when missing.
std::string Opt(const char* fmt, const std::optional<double>& v, double mul = 1.0);

// A CSV field, quoted (RFC 4180) when it holds a comma, quote or line break.
std::string CsvField(const std::string& s);

// `s` with &, <, > and " escaped for HTML text and attribute values.
std::string Html(const std::string& s);

// The warning for a C(t) that levelled off below the target (report and terminal).
std::string CoverageLevelledOffText(const analysis::TrialAnalysis& a);

}  // namespace swarm::report
