// BVH out: our own plain-text writer (HIERARCHY + MOTION).
//
// The file's rest pose is the skeleton's rest pose with every joint world-aligned (BVH has no
// rest rotations): OFFSETs are the rest positions' differences, and each frame's rotations
// are the joints' world rotations relative to their rest, so every joint lands where the
// source's does. Channels: "Zrotation Xrotation Yrotation" on every joint (R = Rz * Rx * Ry,
// MotionBuilder's order), after "Xposition Yposition Zposition" on the roots and on any joint
// whose offset moves during the clip; position channels hold the joint's whole local position
// (as assimp and Blender read them). The Euler angles of consecutive frames are kept
// continuous (no 360-degree jumps, the closer of the two solutions). `top` (uniform scale and
// rotation) and any uniform joint scale are baked into the offsets: BVH has no scale; a
// non-uniform scale keeps only its rotation. Leaf bones named "EndSite_<parent>" (how assimp
// names a BVH End Site) are written as End Sites; other leaves get one half their length.
// Frame Time is dt.
#pragma once
#include <string>

#include "poise/importers/motion_export.hpp"

namespace poise {

// Throws Error(InvalidArgument) when there are no frames or the poses do not match the skeleton.
std::string bvhText(const WrittenMotion& motion);

}  // namespace poise
