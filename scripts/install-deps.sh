#!/usr/bin/env bash
# Installs the Debian 12 packages Airet builds and runs with; installs only what is missing and
# says what it installs. Safe to run again.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git ccache
  libgtest-dev libgmock-dev libbenchmark-dev
  libserd-dev libraptor2-dev libxml2-dev libxxhash-dev
  nlohmann-json3-dev libyaml-cpp-dev libtinyxml2-dev libcli11-dev libfmt-dev libeigen3-dev
  libzmq3-dev cppzmq-dev
  libboost-dev libssl-dev openssl curl  # openssl, curl: the service tests and docs.service run them
  konclude
  clang clang-format libclang-rt-14-dev
  raptor2-utils serdi
  pybind11-dev python3-dev python3-numpy python3-pytest
  # ROS 1 for the ros room (docs/ros.md): roscpp, actionlib, messages, the generators, the tools.
  ros-core-dev libactionlib-dev libmove-base-msgs-dev libstd-msgs-dev ros-message-generation
  python3-genmsg python3-gencpp python3-genpy python3-actionlib-msgs
  python3-rosmaster python3-roslaunch python3-rosservice python3-rostopic python3-rostest
  librostest-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} Debian packages are present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -q
$sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
