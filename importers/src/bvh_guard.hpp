// Checks a BVH document before assimp sees it. assimp 5.2's BVH reader holds a reference into
// its node list while it reads a joint's children, so a CHANNELS line after a child JOINT writes
// through a dangling reference (signal 11, or std::bad_alloc from the garbage); it allocates
// what Frames: and CHANNELS claim before reading the values, and takes any Frame Time. The
// guard checks the whole grammar and the motion data (exactly Frames lines of exactly one
// finite number per channel) and refuses anything else with ImportFailed naming the line.
#pragma once
#include <string>

namespace poise {

// What the guard accepts (docs/import-guards.md says why).
constexpr double kBvhMinFrameTime = 1e-4;  // s, 10 kHz
constexpr double kBvhMaxFrameTime = 1.0;   // s
constexpr long kBvhMaxFrames = 1000000;
constexpr int kBvhMaxDepth = 128;  // joints from ROOT down to an End Site
constexpr int kBvhMaxJoints = 10000;

// `bytes` is the whole .bvh. Throws Error(ImportFailed) saying what is wrong and on which line.
void guardBvh(const std::string& bytes);

}  // namespace poise
