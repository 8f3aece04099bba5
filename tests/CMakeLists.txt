find_package(GTest REQUIRED)
include(GoogleTest)

# A cross build (the preset `mingw`: Windows programs, run under Wine) runs every program
# it tests through CMAKE_CROSSCOMPILING_EMULATOR: add_test(COMMAND TARGET) and
# gtest_discover_tests do so by themselves, the golden cases are given it (SHRT_EMULATOR),
# and the test scripts get a launcher instead of the program (shrt_script_program).
# shrt_script_program(VAR TARGET): what a test script is to run as TARGET, into VAR: the
# program itself, or in a cross build a shell script run/TARGET that runs it so.
function(shrt_script_program var target)
  if(NOT CMAKE_CROSSCOMPILING_EMULATOR)
    set(${var} $<TARGET_FILE:${target}> PARENT_SCOPE)
    return()
  endif()
  set(command "exec")
  foreach(word IN LISTS CMAKE_CROSSCOMPILING_EMULATOR ITEMS $<TARGET_FILE:${target}>)
    string(APPEND command " '${word}'")
  endforeach()
  set(launcher ${CMAKE_CURRENT_BINARY_DIR}/run/${target})
  file(GENERATE OUTPUT ${launcher} CONTENT "#!/bin/sh\n${command} \"$@\"\n"
       FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                        WORLD_READ WORLD_EXECUTE)
  set(${var} ${launcher} PARENT_SCOPE)
endfunction()
shrt_script_program(shrt_run shrt)
# A cross build lists the unit tests when CTest runs, not when it builds: building needs no
# emulator, and a test program that does not start under it fails a test, not the build.
set(shrt_discovery_mode POST_BUILD)
if(CMAKE_CROSSCOMPILING)
  set(shrt_discovery_mode PRE_TEST)
endif()

# Unit and property tests of the libraries, one executable per area.
function(shrt_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE shrt_cli GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 DISCOVERY_MODE ${shrt_discovery_mode}
                       PROPERTIES LABELS unit)
endfunction()

shrt_unit_test(test_math
  unit/angle_test.cpp
  unit/compose_test.cpp
  unit/decompose_exact_test.cpp
  unit/decompose_property_test.cpp
  unit/decompose_singular_test.cpp
  unit/euler_curve_test.cpp
  unit/euler_exact_test.cpp
  unit/euler_property_test.cpp
  unit/normal_matrix_test.cpp
  unit/quaternion_test.cpp
  unit/svd3_test.cpp
  unit/vertex_transform_test.cpp)

shrt_unit_test(test_text
  unit/depfile_test.cpp
  unit/free_later_test.cpp
  unit/json_parse_test.cpp
  unit/json_text_test.cpp
  unit/json_writer_test.cpp
  unit/matrix_text_test.cpp
  unit/number_text_test.cpp
  unit/piece_text_test.cpp
  unit/printable_test.cpp
  unit/run_in_order_test.cpp
  unit/transform_options_test.cpp)
target_compile_definitions(test_text PRIVATE SHRT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# Numbers read and written under a German locale, set by the test's own main() before
# anything else runs (tests/unit/locale_test.cpp).
add_executable(test_locale unit/locale_test.cpp)
target_link_libraries(test_locale PRIVATE shrt_cli GTest::gtest)
target_include_directories(test_locale PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(test_locale DISCOVERY_TIMEOUT 60 DISCOVERY_MODE ${shrt_discovery_mode}
                     PROPERTIES LABELS unit)

shrt_unit_test(test_obj
  unit/apply_obj_test.cpp
  unit/obj_normal_oracle_test.cpp)

# Scenes built in code, shared by make_test_scenes and the unit tests.
add_library(shrt_test_scenes STATIC tools/bake_scene.cpp)
target_link_libraries(shrt_test_scenes PUBLIC nlohmann_json::nlohmann_json shrt_flags)

shrt_unit_test(test_gltf
  unit/accessor_encode_test.cpp
  unit/accessor_read_test.cpp
  unit/animation_test.cpp
  unit/apply_root_test.cpp
  unit/atomic_file_test.cpp
  unit/bake_document_test.cpp
  unit/bake_scene_test.cpp
  unit/bake_ranged_read_test.cpp
  unit/compressed_data_test.cpp
  unit/dataless_buffers_test.cpp
  unit/document_test.cpp
  unit/embed_images_test.cpp
  unit/flatten_document_test.cpp
  unit/flatten_test.cpp
  unit/glb_test.cpp
  unit/held_buffer_test.cpp
  unit/inspect_gltf_test.cpp
  unit/inspect_obj_test.cpp
  unit/inspect_skins_test.cpp
  unit/inspect_output_test.cpp
  unit/lint_input_test.cpp
  unit/lint_test.cpp
  unit/made_later_test.cpp
  unit/node_graph_test.cpp
  unit/node_selector_test.cpp
  unit/rewrite_nodes_in_text_test.cpp
  unit/rewrite_nodes_test.cpp
  unit/scan_node_table_test.cpp
  unit/uri_test.cpp)
# A mapped input that shrinks (SIGBUS), pages given back (/proc/self/smaps): POSIX's.
if(NOT WIN32)
  target_sources(test_gltf PRIVATE unit/mapped_file_test.cpp)
endif()
# The compression tests encode with the libraries' own encoders.
target_link_libraries(test_gltf PRIVATE shrt_test_scenes meshoptimizer::meshoptimizer draco::draco_static)
target_compile_definitions(test_gltf PRIVATE SHRT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# tinygltf (Debian's libtinygltf-dev) as a second reader of accessor data, independent of
# shrt's: tinygltf_check FILE... compares the two (tools/accessor_agreement.hpp); the CLI
# tests run it on the files shrt writes. A Windows build has no tinygltf, and goes without
# it and the tests that need it (below).
if(NOT WIN32)
  find_package(TinyGLTF REQUIRED)
  add_library(shrt_tinygltf_check STATIC tools/accessor_agreement.cpp tools/tinygltf_accessors.cpp)
  target_include_directories(shrt_tinygltf_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  # The static Draco library that shrt_gltf brings bundles stb_image and a tinygltf of its
  # own. libtinygltf.so takes stb_image from libstb.so.0, which its CMake package does not
  # name: unnamed, the linker would find stb_image in Draco's member, and with it Draco's
  # tinygltf in place of this one. So libstb comes first, named, and kept although nothing
  # but a shared library needs it (GCC links --as-needed).
  find_library(SHRT_STB_LIBRARY NAMES stb libstb.so.0 REQUIRED)
  target_link_libraries(shrt_tinygltf_check PUBLIC TinyGLTF::TinyGLTF ${SHRT_STB_LIBRARY} shrt_gltf)
  target_link_options(shrt_tinygltf_check INTERFACE LINKER:--no-as-needed)
  add_executable(tinygltf_check tools/tinygltf_check.cpp)
  target_link_libraries(tinygltf_check PRIVATE shrt_tinygltf_check)

  shrt_unit_test(test_tinygltf unit/tinygltf_check_test.cpp)
  target_link_libraries(test_tinygltf PRIVATE shrt_tinygltf_check)

  # What a baked file draws against what its input draws, read by tinygltf and computed
  # with nothing of shrt's (see its header comment); cli.bake-oracle runs it on the files
  # `shrt bake` writes.
  add_executable(bake_oracle tools/bake_oracle.cpp tools/tinygltf_accessors.cpp)
  target_include_directories(bake_oracle PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(bake_oracle PRIVATE shrt_flags TinyGLTF::TinyGLTF ${SHRT_STB_LIBRARY} glm::glm)
endif()

# Golden tests of the command line: tests/golden/CASE/ holds `args` (one argument a
# line), optional `stdin`, and the expected `stdout`, `stderr` and `status`.
set(SHRT_GOLDEN_DIR ${CMAKE_CURRENT_SOURCE_DIR}/golden)
file(GLOB golden_cases LIST_DIRECTORIES true CONFIGURE_DEPENDS ${SHRT_GOLDEN_DIR}/*)
foreach(case_dir IN LISTS golden_cases)
  if(IS_DIRECTORY ${case_dir})
    get_filename_component(case ${case_dir} NAME)
    add_test(NAME golden.${case}
             COMMAND ${CMAKE_COMMAND} -DSHRT=$<TARGET_FILE:shrt> -DCASE=${case_dir}
                     "-DSHRT_EMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}"
                     -P ${SHRT_GOLDEN_DIR}/run_case.cmake)
    set_tests_properties(golden.${case} PROPERTIES LABELS golden)
  endif()
endforeach()

# Regenerating is explicit: `cmake --build --preset release --target update-golden`,
# then read every changed file (git diff) before committing it.
add_custom_target(update-golden
  COMMAND ${CMAKE_COMMAND} -DSHRT=$<TARGET_FILE:shrt> -DGOLDEN_DIR=${SHRT_GOLDEN_DIR} -DUPDATE=ON
          "-DSHRT_EMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}" -P ${SHRT_GOLDEN_DIR}/run_case.cmake
  DEPENDS shrt
  COMMENT "Rewriting expected outputs in tests/golden from the current shrt"
  VERBATIM)

# The generator of tests/data/ and data/ (see its header comment).
add_executable(make_test_scenes tools/make_test_scenes.cpp)
target_link_libraries(make_test_scenes PRIVATE shrt_gltf shrt_text shrt_test_scenes)
# What a glTF file draws, as triangles two files can be compared by (see its header comment).
add_executable(draw_list tools/draw_list.cpp)
target_link_libraries(draw_list PRIVATE shrt_gltf)

# Whole-command checks that need several steps or other tools. The scripts run on the
# build machine with its tools (bash, cmp, node for the validator, ninja, man); in a cross
# build the program they test runs through the emulator (shrt_script_program, above).
add_test(NAME layers.system-headers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/system_headers.sh ${CMAKE_SOURCE_DIR}/src)
add_test(NAME layers.includes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/layers.sh ${CMAKE_SOURCE_DIR}/src)
shrt_script_program(make_test_scenes_run make_test_scenes)
shrt_script_program(make_big_scene_run make_big_scene)
add_test(NAME data.generated-scenes-current
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_generated.sh ${make_test_scenes_run}
                 ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_SOURCE_DIR}/data)
add_test(NAME cli.glb-self-contained
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/glb_self_contained.sh ${shrt_run}
                 ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_CURRENT_SOURCE_DIR}/validator)
add_test(NAME cli.dataless-buffers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/dataless_buffers.sh ${shrt_run}
                 ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_CURRENT_SOURCE_DIR}/validator)
add_test(NAME cli.depfile-ninja
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/depfile_ninja.sh ${shrt_run} ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME cli.unicode-names
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/unicode_names.sh ${shrt_run} ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME cli.locale-independent
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/locale.sh ${shrt_run} ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME cli.assimp-models
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/assimp_models.sh ${shrt_run}
                 ${CMAKE_CURRENT_SOURCE_DIR}/cli/assimp_models)
add_test(NAME cli.inspect-jobs-same-bytes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/inspect_jobs.sh ${shrt_run} ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME cli.lint-jobs-same-bytes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/lint_jobs.sh ${shrt_run} ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME cli.inspect-changed-file
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/inspect_changed_file.sh ${shrt_run})
add_test(NAME cli.malformed-inputs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/malformed_inputs.sh ${shrt_run})
add_test(NAME cli.man-matches-help
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/man_matches_help.sh ${shrt_run} ${CMAKE_SOURCE_DIR}/man/shrt.1)
# This one and cli.out-of-memory generate their inputs with the benchmarks' make_big_scene,
# built with the tests too (the top CMakeLists.txt), so that the sanitizer build, which has
# no benchmarks, runs the concurrent bake.
add_test(NAME cli.bake-later-same-as-j1
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bake_later.sh ${shrt_run} ${make_big_scene_run})
set_tests_properties(data.generated-scenes-current cli.glb-self-contained cli.dataless-buffers
                     cli.depfile-ninja cli.unicode-names cli.locale-independent cli.man-matches-help
                     cli.inspect-jobs-same-bytes cli.lint-jobs-same-bytes cli.inspect-changed-file
                     cli.malformed-inputs cli.bake-later-same-as-j1 cli.assimp-models
                     PROPERTIES LABELS cli)

# The package users install: the .deb, or in a Windows build the zip, its program run
# through the emulator.
add_test(NAME cli.package
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/package.sh ${CMAKE_BINARY_DIR} ${SHRT_GOLDEN_DIR}
                 ${CMAKE_CROSSCOMPILING_EMULATOR})
set_tests_properties(cli.package PROPERTIES LABELS cli)
if(WIN32)
  add_test(NAME cli.windows-paths
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/windows_paths.sh ${shrt_run} ${CMAKE_CURRENT_SOURCE_DIR}/data)
  set_tests_properties(cli.windows-paths PROPERTIES LABELS cli)
endif()

# Checks a Windows build goes without: those that need tinygltf_check, `cmake --install`
# with the CMake package (cli.install-package), a tmpfs that fills up in a mount namespace
# of its own, with POSIX's error texts (cli.write-failures), system calls traced by strace (cli.durability),
# and an address-space limit, which leaves Wine no room (cli.out-of-memory).
if(NOT WIN32)
  add_test(NAME cli.rewrite-outputs-validate
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/rewrite_outputs.sh $<TARGET_FILE:shrt>
                   ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_CURRENT_SOURCE_DIR}/validator
                   $<TARGET_FILE:tinygltf_check>)
  add_test(NAME cli.bake-outputs-validate
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bake_outputs.sh $<TARGET_FILE:shrt>
                   ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_CURRENT_SOURCE_DIR}/validator
                   $<TARGET_FILE:tinygltf_check>)
  add_test(NAME cli.bake-oracle
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bake_oracle.sh $<TARGET_FILE:shrt>
                   ${CMAKE_CURRENT_SOURCE_DIR}/data $<TARGET_FILE:bake_oracle>)
  add_test(NAME cli.apply-outputs
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/apply_outputs.sh $<TARGET_FILE:shrt>
                   ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_CURRENT_SOURCE_DIR}/validator
                   $<TARGET_FILE:tinygltf_check>)
  add_test(NAME cli.tinygltf-check-exit
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/tinygltf_check_exit.sh $<TARGET_FILE:tinygltf_check>)
  add_test(NAME cli.install-package
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/install.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                   ${CMAKE_CURRENT_SOURCE_DIR}/data)
  # Skipped (77) where unshare may not make a user and mount namespace.
  add_test(NAME cli.write-failures
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/write_failures.sh $<TARGET_FILE:shrt>
                   ${CMAKE_CURRENT_SOURCE_DIR}/data)
  set_tests_properties(cli.write-failures PROPERTIES SKIP_RETURN_CODE 77)
  # Which files are synced, traced with strace: skipped (77) where ptrace is not permitted.
  add_test(NAME cli.durability
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/durability.sh $<TARGET_FILE:shrt>
                   ${CMAKE_CURRENT_SOURCE_DIR}/data $<TARGET_FILE:make_big_scene>)
  set_tests_properties(cli.durability PROPERTIES SKIP_RETURN_CODE 77)
  set_tests_properties(cli.rewrite-outputs-validate cli.bake-outputs-validate cli.bake-oracle cli.apply-outputs
                       cli.tinygltf-check-exit cli.install-package cli.write-failures cli.durability
                       PROPERTIES LABELS cli)
  # shrt on the files glTF-Transform and gltfpack make of the test scenes (tests/ecosystem),
  # in ecosystem-corpus/ of this folder.
  add_test(NAME ecosystem.corpus
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ecosystem/check_corpus.sh $<TARGET_FILE:shrt> $<TARGET_FILE:draw_list>
                   $<TARGET_FILE:tinygltf_check>
                   ${CMAKE_CURRENT_SOURCE_DIR}/validator ${CMAKE_CURRENT_SOURCE_DIR}/ecosystem
                   ${CMAKE_CURRENT_SOURCE_DIR}/data ${CMAKE_SOURCE_DIR}/data
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(ecosystem.corpus PROPERTIES LABELS ecosystem TIMEOUT 600)
  # The sanitizers reserve terabytes of address space: no address-space limit leaves room.
  if(NOT SHRT_SANITIZE)
    add_test(NAME cli.out-of-memory
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/out_of_memory.sh $<TARGET_FILE:shrt> $<TARGET_FILE:make_big_scene>)
    set_tests_properties(cli.out-of-memory PROPERTIES LABELS cli TIMEOUT 300)
    add_test(NAME cli.obj-apply-bounded-memory
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/obj_apply_memory.sh $<TARGET_FILE:shrt>)
    set_tests_properties(cli.obj-apply-bounded-memory PROPERTIES LABELS cli)
  endif()
endif()
