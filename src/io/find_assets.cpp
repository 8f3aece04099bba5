#include "io/find_assets.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace shrt {
namespace {

bool is_asset(const std::filesystem::path& p) {
    std::string ext = p.extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".gltf" || ext == ".glb" || ext == ".obj";
}

}  // namespace

FoundAssets find_assets(const std::vector<std::string>& paths) {
    namespace fs = std::filesystem;
    FoundAssets out;
    for (const std::string& path : paths) {
        std::error_code ec;
        if (path == "-" || !fs::is_directory(path, ec)) {
            out.files.push_back(path);  // a missing file is reported when it is read
            continue;
        }
        std::vector<std::string> found;
        fs::recursive_directory_iterator it(path, ec), end;
        for (; !ec && it != end; it.increment(ec))
            if (it->is_regular_file(ec) && is_asset(it->path())) found.push_back(it->path().string());
        if (ec) out.errors.push_back(path + ": cannot read: " + ec.message());
        std::sort(found.begin(), found.end());
        out.files.insert(out.files.end(), found.begin(), found.end());
    }
    return out;
}

}  // namespace shrt
