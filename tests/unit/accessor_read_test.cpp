// read_accessor against the glTF 2.0 formulas, for every component type, normalized or
// not, and every element size from SCALAR to MAT4 (matrix columns padded to 4 bytes),
// through a strided view. The bytes are
// written here by hand, not by accessor_encode, so that the two do not check each other.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "gltf/accessor.hpp"
#include "gltf/uri.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

struct Case {
    int type;
    int size;
    double lo, hi;  // the type's range of codes
};

// A code of the type for element i, component c: spread over the whole range, ends
// included, so that the -1 clamp of the signed normalized minimum is met.
double code(const Case& k, size_t i, int c) {
    const uint64_t span = static_cast<uint64_t>(k.hi - k.lo);
    const uint64_t step = (i * 16 + static_cast<uint64_t>(c)) * 2654435761u % (span + 1);
    return k.type == 5126 ? (static_cast<double>(step) - 500.0) / 8.0 : k.lo + static_cast<double>(step);
}

void put(std::string& bytes, size_t at, const Case& k, double v) {
    switch (k.type) {
        case 5120: { int8_t x = static_cast<int8_t>(v); std::memcpy(&bytes[at], &x, 1); break; }
        case 5121: { uint8_t x = static_cast<uint8_t>(v); std::memcpy(&bytes[at], &x, 1); break; }
        case 5122: { int16_t x = static_cast<int16_t>(v); std::memcpy(&bytes[at], &x, 2); break; }
        case 5123: { uint16_t x = static_cast<uint16_t>(v); std::memcpy(&bytes[at], &x, 2); break; }
        case 5125: { uint32_t x = static_cast<uint32_t>(v); std::memcpy(&bytes[at], &x, 4); break; }
        default: { float x = static_cast<float>(v); std::memcpy(&bytes[at], &x, 4); break; }
    }
}

TEST(ReadAccessor, EveryComponentTypeAndSizeThroughAStride) {
    const Case cases[] = {{5120, 1, -128, 127}, {5121, 1, 0, 255},   {5122, 2, -32768, 32767},
                          {5123, 2, 0, 65535},  {5125, 4, 0, 1e6},   {5126, 4, 0, 4000}};
    struct Shape {
        const char* name;
        int components, rows;  // rows: of a matrix's columns, 0 for scalars and vectors
    };
    const Shape shapes[] = {{"SCALAR", 1, 0}, {"VEC2", 2, 0}, {"VEC3", 3, 0}, {"VEC4", 4, 0},
                            {"MAT2", 4, 2},   {"MAT3", 9, 3}, {"MAT4", 16, 4}};
    const size_t count = 300;
    for (const Case& k : cases)
        for (const auto& [shape, n, rows] : shapes)
            for (bool normalized : {false, true}) {
                if (normalized && (k.type == 5125 || k.type == 5126)) continue;
                // §3.6.2.4: every column of a matrix starts on a 4-byte boundary (MAT2 of
                // bytes: 2 + 2 padding; MAT3 of bytes: 3 + 1; MAT3 of shorts: 6 + 2).
                const size_t column = rows ? (static_cast<size_t>(rows * k.size) + 3) / 4 * 4 : 0;
                const size_t element = rows ? column * static_cast<size_t>(n / rows) : static_cast<size_t>(k.size * n);
                auto at = [&](int c) {
                    return rows ? static_cast<size_t>(c / rows) * column + static_cast<size_t>(c % rows * k.size)
                                : static_cast<size_t>(c * k.size);
                };
                const size_t stride = (element + 3) / 4 * 4 + 4;  // a gap after every element
                // The view ends where the last element does: an element size counted short
                // would pass, one counted long would not.
                std::string bytes(stride * (count - 1) + element, '\x55');
                for (size_t i = 0; i < count; ++i)
                    for (int c = 0; c < n; ++c) put(bytes, i * stride + at(c), k, code(k, i, c));
                json doc = {{"asset", {{"version", "2.0"}}},
                            {"buffers", json::array({{{"byteLength", bytes.size()},
                                                      {"uri", "data:application/octet-stream;base64," + encode_base64(bytes)}}})},
                            {"bufferViews", json::array({{{"buffer", 0u}, {"byteLength", bytes.size()}, {"byteStride", stride}}})},
                            {"accessors", json::array({{{"bufferView", 0u},
                                                        {"componentType", static_cast<uint64_t>(k.type)},
                                                        {"normalized", normalized},
                                                        {"count", count},
                                                        {"type", shape}}})}};
                std::string error;
                std::optional<Document> d =
                    load_document_from(memory_source(doc.dump()), "mem", ".", LoadOptions{}, error);
                ASSERT_TRUE(d) << error;
                BufferCache cache(*d);
                std::optional<AccessorData> a = read_accessor(*d, cache, 0, error);
                const std::string label = std::to_string(k.type) + " " + shape + (normalized ? " normalized" : "");
                ASSERT_TRUE(a) << label << ": " << error;
                ASSERT_EQ(a->values.size(), count * static_cast<size_t>(n)) << label;
                for (size_t i = 0; i < count; ++i)
                    for (int c = 0; c < n; ++c) {
                        const double v = code(k, i, c);
                        // §3.11: f = max(c / (2^(b-1) - 1), -1) signed, c / (2^b - 1) unsigned.
                        const double expected = !normalized ? (k.type == 5126 ? static_cast<float>(v) : v)
                                                            : std::max(v / k.hi, -1.0);
                        ASSERT_EQ(a->values[i * static_cast<size_t>(n) + static_cast<size_t>(c)], expected)
                            << label << " element " << i << " component " << c;
                    }
            }
}

}  // namespace
}  // namespace shrt
