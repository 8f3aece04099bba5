#include "fuzz_support.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <system_error>

namespace shrt::fuzz {
namespace {

std::filesystem::path make_scratch() {
    std::error_code ec;
    const char* tmpdir = std::getenv("TMPDIR");
    std::filesystem::path root = tmpdir && *tmpdir                             ? std::filesystem::path(tmpdir)
                                 : std::filesystem::is_directory("/dev/shm", ec) ? std::filesystem::path("/dev/shm")
                                                                                 : std::filesystem::temp_directory_path();
    std::string pattern = (root / "shrt-fuzz-XXXXXX").string();
    if (!::mkdtemp(pattern.data())) invariant_failed("cannot make a scratch folder");
    return pattern;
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
