// Writing an Analysis as the CSV tables of docs/interfaces.md §4, all or nothing.
#pragma once
#include <string>

#include "packstat/analyse.hpp"

namespace packstat {

// Writes every table into OUTDIR.tmp-<pid>, then renames it to OUTDIR (an existing OUTDIR is
// first renamed to OUTDIR.old-<pid>, and deleted once the new one is in place). On failure the
// temporary folder is removed and OUTDIR is left as it was.
void write_outputs(const Analysis& a, const std::string& outdir);

// One CSV field: %.10g, or empty for NaN.
std::string csv_number(double x);

}  // namespace packstat
