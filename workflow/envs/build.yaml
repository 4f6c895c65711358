# For users outside this project's Debian image: what building and running packsim/packstat
# needs. UNTESTED here (this project builds with Debian's packages, see the README).
channels:
  - conda-forge
dependencies:
  - cmake >=3.20
  - ninja
  - cxx-compiler
  - eigen >=3.3
  - hdf5
  - yaml-cpp
  - gtest
  - git
