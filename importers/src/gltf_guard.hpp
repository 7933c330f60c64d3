// Checks a glTF document before assimp sees it. assimp 5.2's glTF 2 reader dereferences
// indices without checking them and crashes (found by tools/fuzz.sh): a skin without
// inverseBindMatrices, an index past its array, an accessor past its buffer, a node that is
// its own ancestor. Such files are refused with ImportFailed naming the problem.
#pragma once
#include <string>

namespace poise {

// `bytes` is the whole .gltf or .glb. Throws Error(ImportFailed); returns when the document
// cannot even be split or parsed (assimp then reports that itself).
void guardGltf(const std::string& bytes);

}  // namespace poise
