// Base64 (RFC 4648, with padding): how the HTML report embeds scripts and .glb files.
#pragma once
#include <string>
#include <string_view>

namespace poise {

std::string base64Encode(std::string_view bytes);

}  // namespace poise
