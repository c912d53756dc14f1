find_package(GTest REQUIRED)
find_package(glslang REQUIRED)
find_package(Threads REQUIRED)

# In-process glslang compile/link used by every test that checks emitted GLSL.
file(GLOB support_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(cgc_test_support STATIC ${support_srcs})
target_include_directories(cgc_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(cgc_test_support PUBLIC cgc glslang::glslang
                      glslang::glslang-default-resource-limits Threads::Threads)

# tests/unit/passes holds one <pass>_test.cpp per IR pass.
file(GLOB unit_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/unit/passes/*_test.cpp)
add_executable(cgc_unit_tests ${unit_srcs})
target_link_libraries(cgc_unit_tests PRIVATE cgc cgc_test_support GTest::gtest_main)
target_compile_definitions(cgc_unit_tests PRIVATE
  CGC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
include(GoogleTest)
gtest_discover_tests(cgc_unit_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "CGC_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

# Command-line behaviour: exit codes, -o left untouched on failure, option handling.
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_tests.sh
         $<TARGET_FILE:cgc_cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_scratch)
# cgc -batch: many compiles in one process (tools/cgc/batch.cpp).
add_test(NAME cli_batch COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/batch_tests.sh
         $<TARGET_FILE:cgc_cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_batch_scratch)
# cgc-scan over tests/scan/fixture and tests/cg_corpus: counts, JUnit XML, JSON, exit status.
if(TARGET cgc_scan)
  add_test(NAME scan COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scan/run_scan_tests.sh
           $<TARGET_FILE:cgc_scan> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scan_scratch)
endif()
# The static cgc's one code segment, and cgc-prime reading it into the page cache so that a
# process maps it with huge pages (tools/cgc-prime/main.cpp); skipped where the kernel cannot.
if(CGC_STATIC_CLI)
  add_test(NAME cli_huge_pages COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/huge_pages_test.py
           $<TARGET_FILE:cgc_cli> $<TARGET_FILE:cgc_prime> ${CMAKE_CURRENT_BINARY_DIR}/huge_pages_scratch)
  set_tests_properties(cli_huge_pages PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
# The options of issue 15: diagnostic formats, -nowarn=N, -P, depfiles, several inputs.
add_test(NAME cli_options COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli_options_tests.sh
         $<TARGET_FILE:cgc_cli> ${CMAKE_CURRENT_BINARY_DIR}/cli_options_scratch)

# The sanitizer build renders every scene and program once per renderer, not at every GLSL
# version and optimisation level: those compare pictures the release build already compares,
# and were half of the suite's time under ASan (docs/performance.md, "The test suite's time").
set(render_golden_env "ASAN_OPTIONS=detect_leaks=0")
set(semantic_env "ASAN_OPTIONS=detect_leaks=0")
if(CGC_SANITIZE)
  list(APPEND render_golden_env "CGC_GOLDEN_GL_PATHS=gl:450" "CGC_GOLDEN_OPTIMIZED=0")
  list(APPEND semantic_env "CGC_SEMANTIC_GL=gl:450")
endif()
# Renders through lavapipe and probes pixels. Mesa's driver keeps allocations alive
# until exit, which LeakSanitizer would report; everything else stays checked.
if(TARGET cgrender)
  # cgrender's Vulkan-free core (meshes, scene math, textures, images, layouts, scene files).
  # One binary per test file, so each part can be built and run on its own.
  file(GLOB render_unit_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit_render/*_test.cpp)
  if(NOT CGC_IMAGE_IO STREQUAL "oiio")
    # These check files against OpenImageIO itself, or need PNG.
    list(FILTER render_unit_srcs EXCLUDE REGEX "/(image_io|textures|exr_lite)_test\\.cpp$")
  endif()
  foreach(src ${render_unit_srcs})
    get_filename_component(stem ${src} NAME_WE)
    add_executable(cgrender_${stem} ${src})
    target_link_libraries(cgrender_${stem} PRIVATE cgrender_core GTest::gtest_main)
    target_compile_definitions(cgrender_${stem} PRIVATE CGC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(cgrender_${stem} DISCOVERY_TIMEOUT 60 TEST_PREFIX "render."
      PROPERTIES ENVIRONMENT "CGC_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
  # The builtin image library (CGC_IMAGE_IO=builtin, for the GPU machine) compiled on its own,
  # so the normal build keeps it working.
  set(cgrender_dir ${PROJECT_SOURCE_DIR}/tools/cgrender)
  add_executable(cgrender_builtin_image_library_test
    unit_render_builtin/builtin_image_library_test.cpp ${cgrender_dir}/core/image_io.cpp
    ${cgrender_dir}/core/exr_lite.cpp ${cgrender_dir}/core/image_library/builtin.cpp)
  target_include_directories(cgrender_builtin_image_library_test PRIVATE ${cgrender_dir})
  target_link_libraries(cgrender_builtin_image_library_test PRIVATE GTest::gtest_main)
  gtest_discover_tests(cgrender_builtin_image_library_test DISCOVERY_TIMEOUT 60 TEST_PREFIX "render.")
  # cgrender's command line: usage errors, -o checked before rendering, --strict, -v.
  add_test(NAME cgrender_options COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render/cgrender_options.sh
           $<TARGET_FILE:cgrender> ${CMAKE_CURRENT_BINARY_DIR}/cgrender_options_scratch
           $<TARGET_FILE:cgimgdiff>)
  set_tests_properties(cgrender_options PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" TIMEOUT 300)
  # Skipping what a scene does not need: the pass walk, later frames, pairs, C5060.
  add_test(NAME cgrender_pass_schedule COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render/pass_schedule.sh
           $<TARGET_FILE:cgrender> ${CMAKE_CURRENT_BINARY_DIR}/cgrender_pass_schedule_scratch)
  set_tests_properties(cgrender_pass_schedule PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" TIMEOUT 300)
  if(CGC_IMAGE_IO STREQUAL "oiio") # both write and compare PNG files
    add_test(NAME render_smoke COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render/render_smoke.sh
             $<TARGET_FILE:cgrender> ${CMAKE_CURRENT_BINARY_DIR}/render_scratch)
    set_tests_properties(render_smoke PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" TIMEOUT 300)
    # Every book scene through both compile paths, against tests/golden/render (UPDATE_GOLDEN=1
    # rewrites them).
    add_test(NAME render_golden COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render/golden_images.sh
             $<TARGET_FILE:cgrender> $<TARGET_FILE:cgimgdiff> ${CMAKE_CURRENT_BINARY_DIR}/render_golden)
    set_tests_properties(render_golden PROPERTIES ENVIRONMENT "${render_golden_env}" TIMEOUT 900)
  endif()
  # Every standard-library math function on lavapipe through both compile paths, against a
  # double-precision reference (docs/stdlib-accuracy.md).
  add_executable(stdlib_conformance_test ${CMAKE_CURRENT_SOURCE_DIR}/conformance/stdlib_conformance_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/conformance/stdlib_table_float.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/conformance/stdlib_table_matrix_int_bits.cpp)
  target_link_libraries(stdlib_conformance_test PRIVATE cgrender_core GTest::gtest_main)
  target_compile_definitions(stdlib_conformance_test PRIVATE CGRENDER_PATH="$<TARGET_FILE:cgrender>")
  add_dependencies(stdlib_conformance_test cgrender)
  add_test(NAME stdlib_conformance COMMAND stdlib_conformance_test)
  set_tests_properties(stdlib_conformance PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;CGC_CONFORMANCE_DIR=${CMAKE_CURRENT_BINARY_DIR}/stdlib_conformance"
    TIMEOUT 300)
  # Numerical stability under stress (docs/stability.md): the book's lighting formulas on hard
  # inputs against a double-precision evaluation, and a matrix of scenes x conditions counted
  # for NaN / Inf / negative pixels; label `stress` (scripts/stress.sh runs it on a GPU).
  add_executable(stress_test ${CMAKE_CURRENT_SOURCE_DIR}/stress/stress_test.cpp)
  target_link_libraries(stress_test PRIVATE cgrender_core GTest::gtest_main)
  target_compile_definitions(stress_test PRIVATE CGRENDER_PATH="$<TARGET_FILE:cgrender>"
    CGC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(stress_test cgrender)
  add_test(NAME stress COMMAND stress_test)
  set_tests_properties(stress PROPERTIES LABELS stress
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;CGC_STRESS_QUICK=1;CGC_STRESS_DIR=${CMAKE_CURRENT_BINARY_DIR}/stress"
    TIMEOUT 300)
  # Cg language semantics: each tests/semantic/**/*.cg renders its hand-computed colour through
  # both compile paths and compiles (validated by glslang in-process) for glslf 110/330/300es
  # (and glslv, spirvv, spirvf in vertex/ and textures/); one gtest per program.
  add_executable(semantic_test ${CMAKE_CURRENT_SOURCE_DIR}/semantic/semantic_test.cpp)
  target_link_libraries(semantic_test PRIVATE cgc cgc_test_support GTest::gtest_main)
  target_compile_definitions(semantic_test PRIVATE CGRENDER_PATH="$<TARGET_FILE:cgrender>"
    CGC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(semantic_test cgrender)
  add_test(NAME semantic COMMAND semantic_test)
  set_tests_properties(semantic PROPERTIES ENVIRONMENT "${semantic_env}" TIMEOUT 900)
  # Programs of the real-world corpus (tests/cg_corpus/realworld) rendered through both compile
  # paths, each probed pixel against a value worked out by hand (docs/realworld.md).
  add_test(NAME realworld_renders COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render/realworld_renders.sh
           $<TARGET_FILE:cgrender> ${CMAKE_CURRENT_BINARY_DIR}/realworld_renders_scratch)
  set_tests_properties(realworld_renders PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" TIMEOUT 300)
endif()

# cgc-port (docs/porting.md): every preset of tests/port ported and each exported .glsl
# compiled by glslang as RetroArch's GL driver compiles it (ES 1.00, 1.10, 3.30; linked);
# snapshots in tests/golden/port. The GL render of the ported two-pass preset against the Cg
# one: tests/port/render_port.sh.
add_executable(port_test ${CMAKE_CURRENT_SOURCE_DIR}/port/port_test.cpp)
target_link_libraries(port_test PRIVATE cgc_port_core cgc_test_support GTest::gtest_main)
target_compile_definitions(port_test PRIVATE CGC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(port_test DISCOVERY_TIMEOUT 60 TEST_PREFIX "port."
  PROPERTIES ENVIRONMENT "CGC_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
if(TARGET cgrender AND CGRENDER_GL AND CGC_IMAGE_IO STREQUAL "oiio")
  add_test(NAME port_render COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/port/render_port.sh
           $<TARGET_FILE:cgc_port> $<TARGET_FILE:cgrender> $<TARGET_FILE:cgimgdiff>
           ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/port_render_scratch)
  set_tests_properties(port_render PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0" TIMEOUT 300)
endif()

# The phase layering of docs/architecture.md as a checked rule: no include runs upward.
add_test(NAME layering COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.sh ${PROJECT_SOURCE_DIR})

# Hostile inputs (docs/reliability.md): each case generates an input ten times past a limit and
# runs the built cgc in a child process under a 10 s wall limit and a 1 GiB memory bound.
file(GLOB hostile_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hostile/*.cpp)
add_executable(hostile_inputs_test ${hostile_srcs})
target_link_libraries(hostile_inputs_test PRIVATE cgc_test_support GTest::gtest_main)
target_compile_definitions(hostile_inputs_test PRIVATE CGC_CLI_PATH="$<TARGET_FILE:cgc_cli>")
add_dependencies(hostile_inputs_test cgc_cli)
gtest_discover_tests(hostile_inputs_test DISCOVERY_TIMEOUT 60 TEST_PREFIX "hostile."
  PROPERTIES TIMEOUT 120)

# Fuzz targets (libFuzzer with CGC_FUZZ, else a replaying main) and their replay tests.
add_subdirectory(fuzz)

# The installed package, as a user's build sees it (cmake/CgcPackage.cmake): install into a
# temporary prefix and build tests/install/consumer through find_package(cgc) and pkg-config.
# Skipped (not failed) in the sanitizer and fuzz builds, whose instrumented static libraries a
# plain consumer cannot link.
set(install_consumer_skip "")
if(CGC_SANITIZE OR CGC_FUZZ)
  set(install_consumer_skip "sanitizer/fuzz build: instrumented libraries")
endif()
add_test(NAME install_consumer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.sh
         ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_scratch "${install_consumer_skip}")
set_tests_properties(install_consumer PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900
                     ENVIRONMENT "CXX=${CMAKE_CXX_COMPILER}")
