#!/usr/bin/env bash
# Installs hic-sim's build and test dependencies from Debian's archive. Idempotent: it asks
# apt only for what is missing, so a second run does nothing. Needs root (or sudo).
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libsundials-dev libcli11-dev nlohmann-json3-dev libvalijson-dev libmuparser-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox python3-numpy python3-scipy
  pybind11-dev python3-dev python3-pytest python3-pandas python3-hypothesis
  python3-tqdm python3-venv python3-pip python3-setuptools python3-wheel python3-build lintian
  liburdfdom-dev liborocos-kdl-dev libtinyxml-dev libnlopt-dev
  slurmctld slurmd munge
  clang libclang-rt-14-dev
  strace
  python3-matplotlib jupyter-nbconvert python3-nbformat python3-ipykernel
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
