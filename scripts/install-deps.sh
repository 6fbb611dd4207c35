#!/usr/bin/env bash
# Installs, with apt-get, exactly what the ccnbd toolkit needs to build and test on Debian 12.
# Idempotent: packages already installed are skipped; `apt-get update` runs only when something
# must be installed. Needs root (or sudo).
set -euo pipefail

packages=(
  cmake g++ make git                      # toolchain
  libdeal.ii-dev petsc-dev                # FEM: deal.II 9.4 with PETSc, MPI, Trilinos
  libgmsh-dev gmsh                        # meshes: gmsh 4.8 C++ API (OpenCASCADE)
  libeigen3-dev                           # small dense linear algebra
  libboost-dev                            # Boost.Math: the F and t distributions (compare/stats)
  libcli11-dev nlohmann-json3-dev         # command line, JSON summaries
  libtomlplusplus-dev                     # TOML scene and parameter files (core/params)
  libgtest-dev googletest libbenchmark-dev  # tests and benchmarks
  librsvg2-bin python3                    # PNG copies of the SVG figures (rsvg-convert), report checks
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  sudo="sudo"
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
