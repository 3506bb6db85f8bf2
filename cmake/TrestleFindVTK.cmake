# Finds VTK from either Debian 12 package that provides it, with no hand-set path:
#   libvtk9-dev  -> <prefix>/lib/<arch>/cmake/vtk-9.1 (CMake's default search finds it);
#   paraview-dev -> <prefix>/lib/<arch>/cmake/paraview-5.11/vtk, ParaView's own VTK, one folder
#                   deeper than the default search looks. Its configuration also lists the Python
#                   modules of python3-paraview, so that package must be installed with it.
# The two cannot both be installed with ParaView's Python (python3-paraview conflicts with
# python3-vtk9); an explicit -DVTK_DIR still wins. Sets TRESTLE_VTK_FLAVOUR (libvtk9, paraview).
# Used by the build (TrestleDependencies.cmake) and by the installed TrestleConfig.cmake.

macro(trestle_find_vtk)
  set(_trestle_vtk_hints "")
  foreach(_prefix IN LISTS CMAKE_PREFIX_PATH CMAKE_SYSTEM_PREFIX_PATH)
    file(GLOB _found LIST_DIRECTORIES true "${_prefix}/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-*/vtk"
         "${_prefix}/lib/cmake/paraview-*/vtk")
    list(APPEND _trestle_vtk_hints ${_found})
  endforeach()
  find_package(VTK 9.1 COMPONENTS ${ARGN} QUIET PATHS ${_trestle_vtk_hints})
  if(VTK_FOUND)
    if(VTK_DIR MATCHES "/paraview-[^/]*/vtk/?$")
      set(TRESTLE_VTK_FLAVOUR paraview)
    else()
      set(TRESTLE_VTK_FLAVOUR libvtk9)
    endif()
  endif()
endmacro()
