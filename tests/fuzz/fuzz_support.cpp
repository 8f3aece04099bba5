#include "fuzz_support.hpp"

#ifdef _WIN32
#include <process.h>
#else
#include <unistd.h>
#endif

#include <cstdio>
#include <cstdlib>
#include <string>
#include <system_error>

namespace shrt::fuzz {
namespace {

std::filesystem::path make_scratch() {
    std::error_code ec;
    const char* tmpdir = std::getenv("TMPDIR");
    std::filesystem::path root = tmpdir && *tmpdir                             ? std::filesystem::path(tmpdir)
                                 : std::filesystem::is_directory("/dev/shm", ec) ? std::filesystem::path("/dev/shm")
                                                                                 : std::filesystem::temp_directory_path();
    // A name no one else has: made by this call, not found (mkdtemp is POSIX's only).
    for (unsigned attempt = 0; attempt < 1000; ++attempt) {
        std::filesystem::path dir = root / ("shrt-fuzz-" + std::to_string(::getpid()) + "-" + std::to_string(attempt));
        if (std::filesystem::create_directory(dir, ec)) return dir;
    }
    invariant_failed("cannot make a scratch folder");
}

struct Scratch {
    std::filesystem::path path = make_scratch();
    ~Scratch() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
};

}  // namespace

const std::filesystem::path& scratch_dir() {
    static Scratch scratch;
    return scratch.path;
}

void invariant_failed(const char* what) {
    std::fprintf(stderr, "fuzz invariant failed: %s\n", what);
    std::abort();
}

}  // namespace shrt::fuzz
