// The packstat command line (also called in-process by the tests).
#pragma once
#include <ostream>
#include <string>
#include <vector>

namespace packstat {

// args excludes the program name. Exit status: 0 success, 2 bad input (message on err names
// the file, dataset, option or sample), 1 other failure.
int cli_main(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace packstat
