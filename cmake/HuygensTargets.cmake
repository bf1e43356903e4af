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

include(GNUInstallDirs)

# huygens_install(TARGET...): installs huygens' own targets into the export set huygensTargets (the package
# huygensConfig.cmake, cmake/HuygensPackage.cmake): libraries into lib/, executables into bin/.
function(huygens_install)
  install(TARGETS ${ARGN} EXPORT huygensTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()

# huygens_library(NAME SOURCES ... PUBLIC_DEPS ... PRIVATE_DEPS ...): one library target per folder, huygens_NAME,
# alias huygens::NAME (its name in the installed package too). STATIC, or SHARED with -DBUILD_SHARED_LIBS=ON.
# Installed with its public headers (the folder's include/huygens/...).
function(huygens_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(huygens_${name} ${ARG_SOURCES})
  add_library(huygens::${name} ALIAS huygens_${name})
  set_target_properties(huygens_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(huygens_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(huygens_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  huygens_target_options(huygens_${name})
  if(HUYGENS_WITH_PYTHON)  # python/'s module links the static libraries (shared ones are PIC anyway)
    set_target_properties(huygens_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
  huygens_install(huygens_${name})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include)
    install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endfunction()

# Shared libraries: the installed `huygens` (bin/) finds them in ../lib (the build tree's RPATH is CMake's default).
if(BUILD_SHARED_LIBS)
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()
