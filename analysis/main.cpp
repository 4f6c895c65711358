// packstat: structural and force analysis of a packing. See analysis/README.md.
#include <iostream>
#include <string>
#include <vector>

#include "packstat/cli.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return packstat::cli_main(args, std::cout, std::cerr);
}
