cmake_minimum_required(VERSION 3.25)
project(shrt VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Exact node-transform tool for glTF and OBJ scenes")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

option(SHRT_WERROR "Treat compiler warnings as errors" OFF)
option(SHRT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHRT_SANITIZE_THREAD "Build with ThreadSanitizer" OFF)
option(SHRT_BUILD_TESTS "Build the test suite" ON)
option(SHRT_BUILD_BENCH "Build the benchmarks" ON)
option(SHRT_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
option(SHRT_PORTABLE_IO "Use only POSIX calls for files, none of Linux's own (io/platform.hpp)" OFF)

find_package(glm REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)  # ordered_map::erase(first, last): 3.10.5 on
find_package(meshoptimizer REQUIRED)  # EXT_meshopt_compression (src/codec)
find_package(draco REQUIRED)          # KHR_draco_mesh_compression (src/codec)
# Debian's Draco, shared and static, exports the static library as draco::draco_static; a
# Draco built static only (the Windows build's, .ci/mingw-deps) exports it as draco::draco.
if(NOT TARGET draco::draco_static)
  get_target_property(shrt_draco_type draco::draco TYPE)
  if(shrt_draco_type STREQUAL "STATIC_LIBRARY")
    add_library(draco::draco_static ALIAS draco::draco)
  endif()
endif()

# Flags every target of the project shares.
add_library(shrt_flags INTERFACE)
target_compile_options(shrt_flags INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${SHRT_WERROR}>:-Werror>)
# GCC 12 reports -Wrestrict falsely for `"literal" + std::string` at -O2 and above
# (GCC bug 105329, fixed in 13); every such warning seen here was that one.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(shrt_flags INTERFACE -Wno-restrict)
endif()
target_compile_definitions(shrt_flags INTERFACE GLM_ENABLE_EXPERIMENTAL
                           SHRT_VERSION="${PROJECT_VERSION}")
# M_PI and the other constants of <cmath>, which glibc gives by default, come with this on
# Windows (MinGW-w64's headers, as Microsoft's).
if(WIN32)
  target_compile_definitions(shrt_flags INTERFACE _USE_MATH_DEFINES)
endif()
if(SHRT_SANITIZE)
  target_compile_options(shrt_flags INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(shrt_flags INTERFACE -fsanitize=address,undefined)
endif()
if(SHRT_SANITIZE_THREAD)
  target_compile_options(shrt_flags INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(shrt_flags INTERFACE -fsanitize=thread)
endif()
if(SHRT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SHRT_FUZZ needs clang (libFuzzer): configure with the preset 'fuzz' "
                        "or -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Everything instrumented for coverage and the sanitizers; only the fuzz targets link
  # libFuzzer's main (tests/fuzz).
  target_compile_options(shrt_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(shrt_flags INTERFACE -fsanitize=address,undefined)
endif()
if(SHRT_SANITIZE_THREAD)
  target_compile_options(shrt_flags INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(shrt_flags INTERFACE -fsanitize=thread)
endif()

add_subdirectory(src)

# A large valid glTF scene, for the whole-run benchmarks (bench/inspect_scale) and for the
# CLI tests that need one (tests/cli/bake_later.sh), whichever of them are built:
# make_big_scene --nodes N --bin-mb M [--depth D] [--format glb|gltf] [--meshes K --vertices V ...] OUT
if(SHRT_BUILD_TESTS OR SHRT_BUILD_BENCH)
  add_executable(make_big_scene bench/make_big_scene.cpp)
  target_link_libraries(make_big_scene PRIVATE shrt_gltf shrt_text)
endif()

if(SHRT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SHRT_BUILD_TESTS OR SHRT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(SHRT_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Install and package. Linux: the binary, the man page, the licence and a CMake package
# (find_package(shrt) gives shrt::shrt and shrt_add_asset(), see cmake/shrtConfig.cmake.in),
# and `cpack -G DEB` makes a Debian package whose Depends are computed from the libraries
# the binary links against (dpkg-shlibdeps). Windows: `cpack` makes a zip of one folder with
# shrt.exe (linked statically, cmake/mingw-w64.cmake), the manual as UTF-8 text and the
# licence, for a user without a man reader or a package manager.
set(CPACK_PACKAGE_NAME shrt)
set(CPACK_PACKAGE_CONTACT "shrt developers <shrt@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_STRIP_FILES ON)
if(WIN32)
  find_program(SHRT_GROFF groff REQUIRED)
  set(manual_text ${CMAKE_BINARY_DIR}/shrt.txt)
  add_custom_command(OUTPUT ${manual_text}
                     COMMAND ${CMAKE_COMMAND} -DGROFF=${SHRT_GROFF} -DPAGE=${CMAKE_SOURCE_DIR}/man/shrt.1
                             -DOUT=${manual_text} -P ${CMAKE_SOURCE_DIR}/cmake/man_to_text.cmake
                     DEPENDS man/shrt.1 cmake/man_to_text.cmake
                     COMMENT "Writing the manual as text (shrt.txt)")
  add_custom_target(shrt_manual_text ALL DEPENDS ${manual_text})
  install(TARGETS shrt RUNTIME DESTINATION .)
  install(FILES ${manual_text} DESTINATION .)
  install(FILES LICENSE DESTINATION . RENAME LICENSE.txt)
  set(CPACK_GENERATOR ZIP)
  set(CPACK_PACKAGE_FILE_NAME shrt-${PROJECT_VERSION}-windows-x86_64)
else()
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  set(SHRT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/shrt)
  install(TARGETS shrt EXPORT shrtTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES man/shrt.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
  install(EXPORT shrtTargets NAMESPACE shrt:: DESTINATION ${SHRT_CMAKE_DIR})
  configure_package_config_file(cmake/shrtConfig.cmake.in ${CMAKE_BINARY_DIR}/shrtConfig.cmake
                                INSTALL_DESTINATION ${SHRT_CMAKE_DIR})
  write_basic_package_version_file(${CMAKE_BINARY_DIR}/shrtConfigVersion.cmake COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_BINARY_DIR}/shrtConfig.cmake ${CMAKE_BINARY_DIR}/shrtConfigVersion.cmake
          DESTINATION ${SHRT_CMAKE_DIR})
  set(CPACK_GENERATOR DEB)
  set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
  set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
endif()
include(CPack)
