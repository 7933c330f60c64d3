// What a file's first bytes say it is, so that a wrong format hint is refused with a message
// instead of being handed to the wrong reader (or to whichever reader assimp then guesses).
// Strict on purpose: it names a format only when the file starts like one, so that a real
// file is never refused. Which guard runs for a name no reader claims is another question,
// answered by assimp's own looser signatures (assimp_import.cpp, guard()).
#pragma once
#include <string>
#include <string_view>

namespace poise {

// "bvh", "fbx", "glb", "gltf", "collada", or "" when the bytes match none of them clearly.
std::string sniffFormat(std::string_view bytes);

// Throws Error(InvalidArgument) when `hint` (an extension without the dot, any case) is not
// a format Poise reads, Error(ImportFailed) when the bytes are clearly another format. `what` names the
// input in the message ("the buffer", "'walk.glb'").
void checkFormatMatches(std::string_view bytes, const std::string& hint, const std::string& what);

}  // namespace poise
