# The layering rules of docs/design.md as a test (ctest -R layering): run as
#   cmake -DHUYGENS_SOURCE_DIR=<source tree> -P tests/layering/check_layering.cmake
# and fails, listing every offending line, when
#   1. a file under tracking/ includes a planner/ header (tracking depends on model, estimation and solvers only);
#   2. a file under model/ includes a huygens header of another folder (model is the bottom layer);
#   3. a public header (any */include/**.hpp) includes a heavy third-party header: OMPL, Ipopt (coin/), Ceres,
#      NLopt, yaml-cpp, PLplot, Cyclone DDS, pybind11, sqlite3 or Fast CDR (those stay in the .cpp files that use them).
cmake_minimum_required(VERSION 3.20)
if(NOT HUYGENS_SOURCE_DIR)
  message(FATAL_ERROR "check_layering.cmake: pass -DHUYGENS_SOURCE_DIR=<source tree>")
endif()
set(root "${HUYGENS_SOURCE_DIR}")
set(violations "")

# Appends "FILE: WHY: the include" for every #include line of FILE that matches REGEX.
function(check_includes file regex why)
  file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include")
  foreach(line IN LISTS lines)
    if(line MATCHES "${regex}")
      file(RELATIVE_PATH rel "${root}" "${file}")
      set(violations "${violations}\n  ${rel}: ${why}: ${line}")
    endif()
  endforeach()
  set(violations "${violations}" PARENT_SCOPE)
endfunction()

file(GLOB_RECURSE tracking_files "${root}/tracking/*.hpp" "${root}/tracking/*.cpp" "${root}/tracking/*.h")
foreach(f IN LISTS tracking_files)
  check_includes("${f}" "[<\"]huygens/planner/" "tracking/ includes a planner header")
endforeach()

file(GLOB_RECURSE model_files "${root}/model/*.hpp" "${root}/model/*.cpp" "${root}/model/*.h")
foreach(f IN LISTS model_files)
  check_includes("${f}" "[<\"]huygens/[a-z_]+/" "model/ includes a header above it")
endforeach()
# model/ may include its own headers: drop those matches again.
string(REGEX REPLACE "\n  model/[^\n]*model/ includes a header above it: [^\n]*[<\"]huygens/model/[^\n]*" "" violations
                     "${violations}")

set(heavy "[<\"](ompl/|coin/|coin-or/|Ipopt|IpTNLP|ceres/|nlopt|yaml-cpp/|plplot|plstream|dds/|ddsc/|dds\\.h|"
          "cyclonedds|pybind11/|sqlite3|fastcdr/)")
string(CONCAT heavy ${heavy})
file(GLOB_RECURSE public_headers "${root}/*/include/*.hpp" "${root}/*/include/*.h")
foreach(f IN LISTS public_headers)
  if(f MATCHES "/build[^/]*/")
    continue()
  endif()
  check_includes("${f}" "${heavy}" "public header includes a heavy third-party header")
endforeach()

if(violations)
  message(FATAL_ERROR "layering rules broken (docs/design.md, 'Dependencies point one way'):${violations}")
endif()
list(LENGTH tracking_files nt)
list(LENGTH model_files nm)
list(LENGTH public_headers np)
message(STATUS "layering ok: ${nt} tracking files, ${nm} model files, ${np} public headers checked")
