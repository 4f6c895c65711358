# For users outside this project's Debian image: the Python the scripts need.
# UNTESTED here (this project runs with Debian's python3-* packages and /usr/bin/python3).
channels:
  - conda-forge
dependencies:
  - python >=3.11
  - pandas
  - numpy
  - scipy
  - matplotlib-base
  - h5py
  - pyyaml
  - jsonschema
