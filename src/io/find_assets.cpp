#include "io/find_assets.hpp"

#include "io/asset_kind.hpp"
#include "io/file_path.hpp"

#include <algorithm>
#include <filesystem>

namespace shrt {
FoundAssets find_assets(const std::vector<std::string>& paths) {
    namespace fs = std::filesystem;
    FoundAssets out;
    for (const std::string& path : paths) {
        std::error_code ec;
        if (path == "-" || !fs::is_directory(path_from_utf8(path), ec)) {
            out.files.push_back(path);  // a missing file is reported when it is read
            continue;
        }
        std::vector<std::string> found;
        fs::recursive_directory_iterator it(path_from_utf8(path), ec), end;
        for (; !ec && it != end; it.increment(ec))
            if (it->is_regular_file(ec) && kind_from_extension(utf8_of(it->path())) != AssetKind::unknown)
                found.push_back(utf8_of(it->path()));
        if (ec) out.errors.push_back(path + ": cannot read: " + ec.message());
        std::sort(found.begin(), found.end());
        out.files.insert(out.files.end(), found.begin(), found.end());
    }
    return out;
}

}  // namespace shrt
