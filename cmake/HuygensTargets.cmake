# Warnings and sanitizers are PRIVATE options on huygens' own targets: no directory-wide flags.
function(huygens_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
  if(HUYGENS_FUZZ)  # fuzz/: coverage for libFuzzer on every library the targets link
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
  if(HUYGENS_SANITIZE OR HUYGENS_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
    # Eigen stops trusting glibc's 16-byte malloc alignment under __SANITIZE_ADDRESS__ and switches to its own
    # offset allocation, while Debian's static libceres.a (built without ASan) frees with plain free(): Eigen
    # objects that cross into Ceres (its covariance SVD) were then freed at the wrong address. Restore the assumption
    # both sides share; ASan's malloc is 16-byte aligned on x86-64 too.
    target_compile_definitions(${target} PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)
  endif()
endfunction()

# huygens_library(NAME folder SOURCES ... DEPS ...): one library target per folder, alias huygens::NAME.
function(huygens_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(huygens_${name} STATIC ${ARG_SOURCES})
  add_library(huygens::${name} ALIAS huygens_${name})
  target_include_directories(huygens_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(huygens_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  huygens_target_options(huygens_${name})
  set_target_properties(huygens_${name} PROPERTIES POSITION_INDEPENDENT_CODE ${HUYGENS_WITH_PYTHON})  # python/ links it
endfunction()
