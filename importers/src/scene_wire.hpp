// The bytes the import worker (importers/worker/) sends back to the process that asked it to
// read a file: a SourceScene, or the poise::Error the read threw. Versioned, little-endian,
// one message per reply. The worker read a hostile file and may be under its control, so
// decoding trusts nothing: lengths, counts, the digest and every index are checked.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "poise/error.hpp"
#include "poise/importers/source_scene.hpp"

namespace poise {

// Every message starts with a header of this size: magic, version, kind, payload size, digest.
constexpr size_t kWireHeaderSize = 32;
// No reply is larger (a scene that big is no animation file's).
constexpr uint64_t kWireMaxBytes = uint64_t{4} << 30;

// Thrown by decodeScene for bytes that are not one complete, well-formed message.
class MalformedWire : public Error {
 public:
  explicit MalformedWire(const std::string& message) : Error(ErrorCode::ImportFailed, message) {}
};

std::string encodeScene(const SourceScene& scene);
std::string encodeError(ErrorCode code, const std::string& message);

// The scene the bytes hold. An error message is thrown as the Error it carries, with its own
// code and text; anything else throws MalformedWire.
SourceScene decodeScene(std::string_view bytes);

// The whole message's size once its first kWireHeaderSize bytes are in; throws MalformedWire
// when they are not a header of this version or claim more than kWireMaxBytes.
uint64_t wireMessageSize(std::string_view header);

}  // namespace poise
