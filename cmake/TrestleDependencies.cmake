# Finds every third-party dependency from the Debian 12 packages named in README.md.
# A missing dependency stops the configure step with the name of the package to install.

macro(trestle_require package debian_package)
  find_package(${package} ${ARGN} QUIET)
  if(NOT ${package}_FOUND)
    message(FATAL_ERROR
      "Trestle needs ${package}: install the Debian package '${debian_package}' "
      "(for example: apt-get install ${debian_package}), or run scripts/setup.sh.")
  endif()
endmacro()

trestle_require(Eigen3 libeigen3-dev 3.4 NO_MODULE)
trestle_require(CHOLMOD libsuitesparse-dev)
trestle_require(Spectra libspectra-dev 1.0)
trestle_require(pugixml libpugixml-dev)
trestle_require(CLI11 libcli11-dev CONFIG)
trestle_require(VTK libvtk9-dev 9.1 COMPONENTS CommonCore CommonDataModel IOXML)
if(TRESTLE_BUILD_TESTS)
  trestle_require(Catch2 catch2 2.13)
endif()
