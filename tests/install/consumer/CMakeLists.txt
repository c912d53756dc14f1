# A tiny project that uses an installed cgc, the way a user's build would: through the CMake
# package (find_package(cgc) -> cgc::cgc) or, with -DCGC_CONSUMER_USE_PKGCONFIG=ON, through
# pkg-config's cgc.pc. tests/install/check_install.sh builds it both ways.
cmake_minimum_required(VERSION 3.25)
project(cgc_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
option(CGC_CONSUMER_USE_PKGCONFIG "Find cgc through pkg-config instead of its CMake package" OFF)

add_executable(cgc_consumer main.cpp)
if(CGC_CONSUMER_USE_PKGCONFIG)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CGC REQUIRED IMPORTED_TARGET cgc)
  target_link_libraries(cgc_consumer PRIVATE PkgConfig::CGC)
else()
  find_package(cgc 0.1 REQUIRED CONFIG)
  target_link_libraries(cgc_consumer PRIVATE cgc::cgc)
endif()
