# Toolchain file: 64-bit Windows programs made on Debian with MinGW-w64
# (g++-mingw-w64-x86-64-posix, whose POSIX thread model gives std::thread and std::mutex),
# and run under Wine (wine64) by CTest through cmake/wine-run.
#
# Libraries are looked for only in MinGW's sysroot and in the folders of
# CMAKE_FIND_ROOT_PATH given on the command line or by the preset `mingw`
# (build/mingw-deps, made by .ci/mingw-deps), never among the host's.
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR x86_64)

set(SHRT_MINGW_TRIPLET x86_64-w64-mingw32)
set(CMAKE_C_COMPILER ${SHRT_MINGW_TRIPLET}-gcc-posix)
set(CMAKE_CXX_COMPILER ${SHRT_MINGW_TRIPLET}-g++-posix)
set(CMAKE_RC_COMPILER ${SHRT_MINGW_TRIPLET}-windres)

list(APPEND CMAKE_FIND_ROOT_PATH /usr/${SHRT_MINGW_TRIPLET})
foreach(dir IN LISTS CMAKE_FIND_ROOT_PATH)
  if(NOT IS_DIRECTORY "${dir}")
    message(FATAL_ERROR "${dir} is missing: .ci/mingw-deps installs MinGW-w64 and makes build/mingw-deps")
  endif()
endforeach()
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# The C and C++ runtimes and winpthread linked in: a program runs without DLLs beside it.
set(CMAKE_EXE_LINKER_FLAGS_INIT -static)

# Each build tree gets a Wine prefix of its own, made on first use.
set(CMAKE_CROSSCOMPILING_EMULATOR ${CMAKE_CURRENT_LIST_DIR}/wine-run --prefix ${CMAKE_BINARY_DIR}/wine-prefix)
