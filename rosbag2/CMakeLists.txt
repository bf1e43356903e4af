# rosbag2/: ROS 2 recordings (docs/rosbag2.md): metadata.yaml, sqlite3 and mcap storage, CDR messages, JointState
# bags <-> wheel logs. Its third-party libraries are found here and stay PRIVATE: Fast CDR (src/cdr.cpp), yaml-cpp
# (src/metadata.cpp), SQLite (src/sqlite_storage.cpp), zstd and LZ4 (src/mcap_reader.cpp), zlib's CRC-32
# (src/crc32.cpp). The pkg-config targets are GLOBAL so that tests/rosbag2 and bench/bench_rosbag2.cpp can link them
# too (they check our files with SQLite and make mcap files).
find_package(fastcdr QUIET CONFIG)
huygens_require(fastcdr_FOUND "eProsima Fast CDR" libfastcdr-dev)
pkg_check_modules(SQLITE3 QUIET IMPORTED_TARGET GLOBAL sqlite3)
huygens_require(SQLITE3_FOUND "SQLite 3" libsqlite3-dev)
pkg_check_modules(ZSTD QUIET IMPORTED_TARGET GLOBAL libzstd)
huygens_require(ZSTD_FOUND "zstd" libzstd-dev)
pkg_check_modules(LZ4 QUIET IMPORTED_TARGET GLOBAL liblz4)
huygens_require(LZ4_FOUND "LZ4" liblz4-dev)
find_package(ZLIB QUIET)
huygens_require(ZLIB_FOUND "zlib" zlib1g-dev)

file(GLOB HUYGENS_ROSBAG2_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
huygens_library(rosbag2 SOURCES ${HUYGENS_ROSBAG2_SOURCES} PUBLIC_DEPS huygens::estimation
                PRIVATE_DEPS fastcdr yaml-cpp PkgConfig::SQLITE3 PkgConfig::ZSTD PkgConfig::LZ4 ZLIB::ZLIB)
