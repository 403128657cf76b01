# --- data: fetching datasets (cpp-httplib, OpenSSL for SHA-256) ---
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
find_package(OpenSSL REQUIRED)
motiongen_library(motiongen_data SOURCES fetch.cpp file_facts.cpp index.cpp PUBLIC motiongen_mocap
                  PRIVATE PkgConfig::HTTPLIB OpenSSL::Crypto OpenSSL::SSL)
