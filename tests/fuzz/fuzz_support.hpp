// Shared by the fuzz targets: the fuzzed bytes as a document, and a private scratch folder.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace shrt::fuzz {

// Relative URIs of a fuzzed document resolve against this folder, which never exists, so
// no target reads a file: external URIs are refused (outside the folder) or not found.
inline const std::filesystem::path kNoSuchDir = "/nonexistent-shrt-fuzz/asset";

// A folder of this process's own in $TMPDIR (else /dev/shm, where syncs cost nothing, else
// the temporary folder), made on first use and removed at exit; the only place a target
// writes.
const std::filesystem::path& scratch_dir();

// Stops the process (a crash for libFuzzer) when an invariant does not hold.
[[noreturn]] void invariant_failed(const char* what);

inline std::string bytes_of(const uint8_t* data, size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace shrt::fuzz
