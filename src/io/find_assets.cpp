#include "io/find_assets.hpp"

#include "io/asset_kind.hpp"

#include <algorithm>
#include <filesystem>

namespace shrt {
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
            if (it->is_regular_file(ec) && kind_from_extension(it->path().string()) != AssetKind::unknown) found.push_back(it->path().string());
        if (ec) out.errors.push_back(path + ": cannot read: " + ec.message());
        std::sort(found.begin(), found.end());
        out.files.insert(out.files.end(), found.begin(), found.end());
    }
    return out;
}

}  // namespace shrt
