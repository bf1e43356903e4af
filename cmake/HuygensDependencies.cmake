# Finds every third-party package huygens uses, at configure time, so that a missing
# package stops the build here with the Debian package that provides it.
include(FindPackageMessage)

macro(huygens_require found what debian_package)
  if(NOT ${found})
    message(FATAL_ERROR "huygens: ${what} not found. Install it with: apt-get install ${debian_package} (scripts/demo and scripts/test do this)")
  endif()
endmacro()

find_package(Eigen3 3.3 QUIET NO_MODULE)
huygens_require(Eigen3_FOUND "Eigen 3" libeigen3-dev)

find_package(yaml-cpp QUIET)
huygens_require(yaml-cpp_FOUND "yaml-cpp" libyaml-cpp-dev)

if(NOT HUYGENS_FUZZ)  # the fuzz configuration builds no CLI and no figures
  find_package(CLI11 QUIET CONFIG)
  huygens_require(CLI11_FOUND "CLI11" libcli11-dev)
endif()

find_package(nlohmann_json 3 QUIET CONFIG)
huygens_require(nlohmann_json_FOUND "nlohmann-json" nlohmann-json3-dev)

find_package(Ceres QUIET)
huygens_require(Ceres_FOUND "Ceres Solver" libceres-dev)

include(HuygensFindNLoptCxx)
huygens_find_nlopt_cxx(QUIET)
huygens_require(NLopt_FOUND "NLopt (C++)" libnlopt-cxx-dev)

if(HUYGENS_WITH_OMPL)
  find_package(ompl QUIET)
  huygens_require(OMPL_FOUND "OMPL" "libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev")
  find_package(Boost QUIET COMPONENTS serialization filesystem system)
  huygens_require(Boost_FOUND "Boost serialization/filesystem/system" "libboost-serialization-dev libboost-filesystem-dev libboost-system-dev")
  if(NOT TARGET huygens_ompl)
    add_library(huygens_ompl INTERFACE)
    target_include_directories(huygens_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
    target_link_libraries(huygens_ompl INTERFACE ${OMPL_LIBRARIES} Boost::serialization Boost::filesystem Boost::system)
  endif()
endif()

find_package(PkgConfig QUIET)
huygens_require(PKG_CONFIG_FOUND "pkg-config" pkg-config)
if(HUYGENS_WITH_IPOPT)
  pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
  huygens_require(IPOPT_FOUND "Ipopt" coinor-libipopt-dev)
endif()
if(HUYGENS_WITH_PLOTS AND NOT HUYGENS_FUZZ)  # the fuzz configuration builds no figures
  pkg_check_modules(PLPLOT QUIET IMPORTED_TARGET plplot-c++ plplot)  # the C library too: plsabort
  huygens_require(PLPLOT_FOUND "PLplot C++" "libplplot-dev plplot-driver-cairo")
endif()

if(HUYGENS_BUILD_TESTS)
  find_package(GTest QUIET)
  huygens_require(GTest_FOUND "GoogleTest" "libgtest-dev googletest")
endif()
if(HUYGENS_BUILD_BENCH)
  find_package(benchmark QUIET)
  huygens_require(benchmark_FOUND "Google Benchmark" libbenchmark-dev)
endif()

# The Python module (python/): on when pybind11 (pybind11-dev) and Python 3 with NumPy are found, except with the
# sanitizers (an ASan module does not load into the interpreter without LD_PRELOAD) and in the fuzz configuration.
find_package(Python3 QUIET COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND)
  find_package(pybind11 2.6 QUIET CONFIG)
endif()
if(pybind11_FOUND AND NOT HUYGENS_SANITIZE AND NOT HUYGENS_FUZZ)
  set(huygens_python_default ON)
else()
  set(huygens_python_default OFF)
endif()
option(HUYGENS_WITH_PYTHON "The Python module `huygens` (python/, docs/python.md): pybind11 + NumPy" ${huygens_python_default})
if(HUYGENS_WITH_PYTHON)
  huygens_require(pybind11_FOUND "pybind11 with Python 3 and NumPy" "pybind11-dev python3-dev python3-numpy")
endif()

message(STATUS "huygens: Eigen ${Eigen3_VERSION}, Ceres ${Ceres_VERSION}, NLopt ${NLopt_VERSION}, OMPL ${OMPL_VERSION}, Ipopt ${IPOPT_VERSION}, PLplot ${PLPLOT_plplot_VERSION}, nlohmann-json ${nlohmann_json_VERSION}")
