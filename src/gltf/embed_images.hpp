// Images moved into a GLB's BIN chunk (CLI.md: a .glb written is self-contained): each
// image with a uri gets a bufferView of buffer 0 and a mimeType in place of its uri.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "gltf/document.hpp"

namespace shrt {

// The media type an image's first bytes announce (PNG, JPEG, WebP, KTX2); empty for none.
std::string_view image_type_from_bytes(std::string_view head);

// The media type a file name's extension stands for (.png, .jpg, .jpeg, .webp, .ktx2, in
// any case); empty for any other.
std::string_view image_type_from_name(std::string_view name);

// Every image of `doc` with a uri (a data URI, or a file the sandbox allows) appended to
// `bin`, 4-byte aligned, behind a new bufferView of buffer 0 added to `out`'s bufferViews.
// `out`'s images (a copy of the document's, made when one has a uri) name that view and a
// mimeType where the uri was, every other member kept in place. The mimeType is the one
// the image states, else its data URI's image/ media type, else what its bytes announce,
// else what its file name's extension says; an image none of them tells is refused.
// Errors name the image, e.g. "images[2]: 'a.bin': not PNG, JPEG, WebP or KTX2 ...".
bool embed_images(const Document& doc, nlohmann::ordered_json& out, HeldBuffer& bin, std::string& error);

}  // namespace shrt
