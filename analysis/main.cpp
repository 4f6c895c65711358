// packstat: structural and force analysis of a packing. See analysis/README.md.
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "packstat/cli.hpp"

int main(int argc, char** argv) {
  std::signal(SIGPIPE, SIG_IGN);  // a closed stdout is reported below, not a silent death
  std::vector<std::string> args(argv + 1, argv + argc);
  const int status = packstat::cli_main(args, std::cout, std::cerr);
  // The summary is the caller's record: lost to a full or closed stdout, it is a failure.
  std::cout.flush();
  if (std::cout && std::fflush(stdout) == 0) return status;
  std::cerr << "packstat: failure: cannot write to the standard output: "
            << (errno ? std::strerror(errno) : "write error") << "\n";
  return status == 0 ? 1 : status;
}
