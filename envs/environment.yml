# Conda environment for machines without Debian 12 (other Linux distributions, macOS).
# The tested route is Debian 12 with envs/setup.sh (envs/debian-packages.txt); this file is
# offered as is. Note: envs/test.sh installs through apt, and the workflow and scripts call
# /usr/bin/python3 and /usr/bin/snakemake by name, so under conda run the build and test
# commands of README.md directly with the environment's cmake, ctest, python and snakemake.
#   conda env create -f envs/environment.yml && conda activate chute
name: chute
channels:
  - conda-forge
  - bioconda            # snakemake-minimal
dependencies:
  # build and C++ tests
  - cxx-compiler        # C++20 compiler (GCC >= 10 or clang >= 12)
  - cmake >=3.22
  - make
  - eigen >=3.4
  - hdf5
  - tomlplusplus >=3
  - gtest
  - benchmark
  - git
  # workflow and analysis
  - python >=3.10
  - snakemake-minimal
  - numpy
  - scipy
  - matplotlib
  - h5py
  - tomli-w            # rules/scenes.py writes the scenes
  - pytest
  - flake8             # the Python lint (.flake8)
  - black              # the Python format (black --line-length 100)
  # paper (texlive-core has no journal classes; a system TeX Live may be needed)
  - texlive-core        # linux-64 and osx only
