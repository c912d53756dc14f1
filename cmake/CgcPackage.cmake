# Installation and packaging: `cmake --install build --prefix X` puts the tools in X/bin, the
# static libraries in X/lib, the public headers in X/include/cgc, man pages in
# X/share/man/man1, and two ways for another build to find the library:
#   - a CMake package, X/lib/cmake/cgc: find_package(cgc) -> cgc::cgc (cgcConfig.cmake finds
#     SPIRV-Tools, which the static SPIR-V backend needs at link time);
#   - a pkg-config file, X/lib/pkgconfig/cgc.pc, relocatable (its prefix is found from the
#     file's own place), listing the static libraries in link order.
# tests/install/check_install.sh installs into a temporary prefix and builds a consumer both
# ways (ctest install_consumer).
include(CMakePackageConfigHelpers)

# Every library cgc::cgc links (they are static), in an order a one-pass linker accepts.
set(cgc_installed_libraries cgc cgc_sema cgc_glsl cgc_spirv cgc_frontend cgc_ir_passes cgc_ir
    cgc_profiles cgc_base)

install(TARGETS ${cgc_installed_libraries} EXPORT cgcTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS cgc_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(tool cgrender cgimgdiff cgc_scan cgc_port cgc_prime)
  if(TARGET ${tool})
    install(TARGETS ${tool} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()
# The installed cgc read into the page cache in 2 MiB pieces, as the build does with its own
# (tools/cgc-prime/main.cpp); best effort: a kernel that cannot leaves it as it was.
# The prefix is the one given at install time (cmake --install --prefix), hence escaped.
set(cgc_installed_bin "\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}")
install(CODE "execute_process(COMMAND \"${cgc_installed_bin}/cgc-prime\" \"${cgc_installed_bin}/cgc\")")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/cgc ${cgc_generated_include_dir}/cgc
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_SOURCE_DIR}/docs/man/cgc.1 ${PROJECT_SOURCE_DIR}/docs/man/cgrender.1
              ${PROJECT_SOURCE_DIR}/docs/man/cgc-port.1 ${PROJECT_SOURCE_DIR}/docs/man/cgc-prime.1
        DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/README.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(cgc_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/cgc)
install(EXPORT cgcTargets NAMESPACE cgc:: DESTINATION ${cgc_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/cgcConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cgcConfig.cmake
                              INSTALL_DESTINATION ${cgc_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cgcConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cgcConfig.cmake ${PROJECT_BINARY_DIR}/cgcConfigVersion.cmake
        DESTINATION ${cgc_cmake_dir})

file(RELATIVE_PATH CGC_PC_PREFIX_FROM_PCDIR /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
string(REGEX REPLACE "/$" "" CGC_PC_PREFIX_FROM_PCDIR "${CGC_PC_PREFIX_FROM_PCDIR}")
list(TRANSFORM cgc_installed_libraries PREPEND "-l" OUTPUT_VARIABLE cgc_pc_flags)
list(JOIN cgc_pc_flags " " CGC_PC_LIBS)
configure_file(${PROJECT_SOURCE_DIR}/cmake/cgc.pc.in ${PROJECT_BINARY_DIR}/cgc.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/cgc.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
