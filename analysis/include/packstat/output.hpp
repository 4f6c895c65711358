// Writing an Analysis as the CSV tables of docs/interfaces.md §4, all or nothing.
#pragma once
#include <string>

#include "packstat/analyse.hpp"

namespace packstat {

// Writes every table into OUTDIR.tmp-<pid>, then renames it to OUTDIR (an existing OUTDIR is
// first renamed to OUTDIR.old-<pid>, and deleted once the new one is in place). On failure the
// temporary folder is removed and OUTDIR is left as it was.
// Refuses (InputError) an existing OUTDIR that holds anything packstat does not write.
void write_outputs(const Analysis& a, const std::string& outdir);

// Before anything is read: refuses (InputError) an OUTDIR that is the input or contains it,
// an existing file, or a folder holding files packstat did not write (it would be replaced).
void check_output_folder(const std::string& outdir, const std::string& input);

// One CSV field: %.10g, or empty for NaN.
std::string csv_number(double x);

}  // namespace packstat
