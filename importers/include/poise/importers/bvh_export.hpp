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
// non-uniform scale keeps only its rotation. A leaf bone named "EndSite_<parent>" (how assimp
// names a BVH End Site) that is its parent's only child is written as that parent's End Site;
// other leaves stay joints without an End Site (which assimp and Blender read; an invented
// End Site would come back as a bone and move the head top or toe ends the bone map uses).
// Frame Time is dt, with nine decimals.
#pragma once
#include <string>

#include "poise/importers/motion_export.hpp"

namespace poise {

// Throws Error(InvalidArgument) when there are no frames or the poses do not match the skeleton.
std::string bvhText(const WrittenMotion& motion);

}  // namespace poise
