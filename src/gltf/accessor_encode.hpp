// Accessor values back into bytes, the inverse of read_accessor: float32, or integers with
// the glTF 2.0 §3.11 formulas for normalized ones (KHR_mesh_quantization), e.g. int8
// c = round(f·127).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace shrt {

// True when every value can be stored as `component_type` without changing what reads
// back beyond the type's own rounding: normalized values within [-1, 1] (signed) or
// [0, 1] (unsigned), unnormalized values whole and in range, floats finite or not.
bool values_fit(const std::vector<double>& values, int component_type, bool normalized);

// Tightly packed little-endian components (the caller checked values_fit).
std::string encode_values(const std::vector<double>& values, int component_type, bool normalized);
// The same into `out`, which has room for them.
void encode_values_into(const std::vector<double>& values, int component_type, bool normalized, char* out);

// `n` values as float32 into `out`, which has room for them; false when one of them, once
// rounded to float, is infinite or NaN (the caller then finds which). No early exit, so
// that the loop vectorizes: it writes every float a bake makes.
bool encode_floats_into(const double* values, size_t n, char* out);

// Indices as unsigned bytes, shorts or ints (5121, 5123, 5125), each of which fits.
std::string encode_indices(const std::vector<uint32_t>& indices, int component_type);
// The same into `out`, which has room for them.
void encode_indices_into(const std::vector<uint32_t>& indices, int component_type, char* out);

// The component as the buffer holds it: the float32 value, or the integer code (for
// normalized types too). Accessor min/max are stated in these terms (glTF 2.0 §5.1.1).
double buffer_value(double value, int component_type, bool normalized);

}  // namespace shrt
