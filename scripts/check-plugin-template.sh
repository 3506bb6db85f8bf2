#!/usr/bin/env bash
# Installs Trestle from the Release build into a temporary prefix, builds the out-of-tree
# examples/plugin-template against it (find_package(Trestle COMPONENTS core vbi) and nothing
# else, with VTK hidden from CMake: such a plugin must not need it) and runs its test: the
# installed package is all a plugin author needs. Also checks that the installation writes
# nothing into the build tree and that the component vtk finds the VTK the build used.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh  # the Debian packages and the Release build to install
build_dir=${TRESTLE_BUILD_DIR:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
touch "$tmp/before-install"
sleep 1  # file times have a resolution of a second on some file systems
cmake --install "$build_dir" --prefix "$tmp/prefix" >/dev/null
written=$(find "$build_dir" -newer "$tmp/before-install" -print -quit)
if [ -n "$written" ]; then
  echo "check-plugin-template: cmake --install wrote into the build tree: $written" >&2
  exit 1
fi

# The ParaView writers' component finds the VTK the build used.
mkdir -p "$tmp/vtk-consumer"
printf '%s\n' 'cmake_minimum_required(VERSION 3.25)' 'project(TrestleVtkConsumer LANGUAGES CXX)' \
       'find_package(Trestle 0.1 REQUIRED COMPONENTS vtk)' 'message(STATUS "trestle-vtk-dir=${VTK_DIR}")' \
       >"$tmp/vtk-consumer/CMakeLists.txt"
built_with=$(sed -n 's/^VTK_DIR:[A-Z]*=//p' "$build_dir/CMakeCache.txt")
found=$(cmake -S "$tmp/vtk-consumer" -B "$tmp/vtk-consumer/build" -DCMAKE_PREFIX_PATH="$tmp/prefix" |
        sed -n 's/^-- trestle-vtk-dir=//p')
if [ -z "$found" ] || [ "$(realpath "$found")" != "$(realpath "$built_with")" ]; then
  echo "check-plugin-template: find_package(Trestle COMPONENTS vtk) found VTK in '$found', the build used '$built_with'" >&2
  exit 1
fi

cmake -S examples/plugin-template -B "$tmp/build" -DCMAKE_PREFIX_PATH="$tmp/prefix" \
      -DCMAKE_DISABLE_FIND_PACKAGE_VTK=ON >/dev/null
cmake --build "$tmp/build" -j"${TRESTLE_JOBS:-2}" >/dev/null
cd "$tmp/build"
ctest --output-on-failure
