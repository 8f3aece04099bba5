// Fuzz target: the quick JSON parser against nlohmann's. Wherever the quick one gives a
// value, nlohmann must give the same one (types, key order, bits); it must never accept
// what nlohmann refuses.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "fuzz_support.hpp"
#include "text/json_parse.hpp"

namespace {

using json = nlohmann::ordered_json;

bool same(const json& a, const json& b) {
    if (a.type() != b.type()) return false;
    switch (a.type()) {
        case json::value_t::object: {
            if (a.size() != b.size()) return false;
            for (auto i = a.begin(), j = b.begin(); i != a.end(); ++i, ++j)
                if (i.key() != j.key() || !same(i.value(), j.value())) return false;
            return true;
        }
        case json::value_t::array: {
            if (a.size() != b.size()) return false;
            for (size_t i = 0; i < a.size(); ++i)
                if (!same(a[i], b[i])) return false;
            return true;
        }
        case json::value_t::number_float: {
            const double x = a.get<double>(), y = b.get<double>();
            return std::memcmp(&x, &y, sizeof x) == 0;
        }
        default: return a == b;
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace shrt;
    const std::string text = fuzz::bytes_of(data, size);
    std::optional<json> quick = parse_json_quickly(text);
    if (!quick) return 0;
    json full;
    try {
        full = json::parse(text);
    } catch (const json::exception&) {
        fuzz::invariant_failed("the quick parser accepted what nlohmann refuses");
    }
    if (!same(*quick, full)) fuzz::invariant_failed("the quick parser read a value differently from nlohmann");
    return 0;
}
