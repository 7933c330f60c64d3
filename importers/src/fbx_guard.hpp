// Checks an FBX file before assimp sees it. assimp 5.2's binary tokenizer checks each record
// against its parent, but sizes an array as a 32-bit product of its element count: a raw
// array's check wraps, and a zlib array is allocated and inflated into as large as it claims
// (0x7FFFFFFF floats: 20 s and 4.2 GB before the file was accepted). Its tokenizer and parser
// recurse once per nested list or brace, and the ASCII parser reserves whatever a `*N` count
// says; a skin cluster naming a missing vertex, or embedded base64 of the wrong length, aborts
// the process. The guard walks the whole node tree of a binary file (every length, offset,
// property and array, and the skin clusters' indices) and scans an ASCII one's braces, counts
// and embedded content, and refuses anything out of bounds with ImportFailed naming the byte
// (binary) or line (ASCII) and the record.
#pragma once
#include <cstdint>
#include <string>

namespace poise {

// What the guard accepts (docs/import-guards.md says why).
constexpr int kFbxMaxDepth = 64;                             // nested node lists or braces
constexpr uint64_t kFbxMaxArrayBytes = uint64_t(512) << 20;  // all arrays, uncompressed
constexpr uint64_t kFbxMaxZlibRatio = 1032;                  // deflate's ceiling
constexpr uint64_t kFbxMaxAsciiBytes = uint64_t(512) << 20;

// `bytes` is the whole .fbx, binary ("Kaydara FBX Binary") or ASCII. Throws Error(ImportFailed).
void guardFbx(const std::string& bytes);

}  // namespace poise
