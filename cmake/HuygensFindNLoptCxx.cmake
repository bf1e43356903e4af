# huygens_find_nlopt_cxx([REQUIRED]): finds NLopt's C++ package (target NLopt::nlopt_cxx). Debian ships two packages
# named NLopt, lib/<arch>/cmake/nlopt (C, NLopt::nlopt) and lib/<arch>/cmake/nlopt_cxx (C++), and the standard
# search finds the C one first: the nlopt_cxx folders of every prefix are given as hints, searched before it. A user's
# -DNLopt_DIR=... still wins. Used by HuygensDependencies.cmake and by the installed huygensConfig.cmake.
macro(huygens_find_nlopt_cxx)
  set(_huygens_nlopt_hints "")
  foreach(_huygens_prefix IN LISTS CMAKE_PREFIX_PATH CMAKE_SYSTEM_PREFIX_PATH)
    if(CMAKE_LIBRARY_ARCHITECTURE)
      list(APPEND _huygens_nlopt_hints "${_huygens_prefix}/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx")
    endif()
    list(APPEND _huygens_nlopt_hints "${_huygens_prefix}/lib/cmake/nlopt_cxx" "${_huygens_prefix}/lib64/cmake/nlopt_cxx")
  endforeach()
  find_package(NLopt ${ARGN} CONFIG HINTS ${_huygens_nlopt_hints})
  if(NLopt_FOUND AND NOT TARGET NLopt::nlopt_cxx)
    set(NLopt_FOUND FALSE)  # the C package (NLopt::nlopt): not the one huygens::solvers links
  endif()
  unset(_huygens_nlopt_hints)
  unset(_huygens_prefix)
endmacro()
