// FBX out (binary FBX 7.5) through assimp's exporter: the skeleton as LimbNodes with one
// animation stack, and the source's meshes with their skins and materials when asked.
//
// Units and axes: the uniform scale of `top` becomes the file's UnitScaleFactor
// (centimetres per unit) and its rotation is baked into the root bones, so the file is Y up
// with no scaled parent node. The frame rate goes into GlobalSettings (TimeMode, or
// CustomFrameRate for a rate FBX has no mode for), so Blender and engines play it at dt.
//
// Armature: assimp writes a node as a LimbNode only when a mesh's skin lists it, and Blender,
// Unity and Unreal build an armature only from LimbNodes. Every bone is therefore put in a
// skin: the source's skinned meshes list their joints, the other bones are added to the
// first skin with no weights, and a source without a skinned mesh (every BVH, the CMU FBX
// files) gets one placeholder: a mesh "poise_skeleton" of one small triangle at the first
// root, bound to it. docs/export.md says what assimp's FBX export loses (among it: a
// skin is bound at the rest pose, whatever the inverse bind matrices say).
#pragma once
#include <string>

#include "poise/importers/motion_export.hpp"
#include "poise/importers/source_scene.hpp"

namespace poise {

// Name of the placeholder mesh (and its node) of a file written without a skinned mesh.
inline constexpr const char* kFbxPlaceholderMesh = "poise_skeleton";

struct FbxExportOptions {
  bool include_meshes = true;  // the scene's meshes (when its skeleton is the motion's)
};

// The .fbx bytes. `scene` may be null (no meshes then). FBX finds skin bones and animated
// nodes by name: a bone whose name an earlier bone (or "RootNode", or the placeholder) has is
// written as "<name>_2" (_3, ...). Throws Error(InvalidArgument) on an empty motion or poses
// that do not match the skeleton; IoFailed when assimp's exporter fails.
std::string fbxBinary(const SourceScene* scene, const WrittenMotion& motion, const FbxExportOptions& options = {});

}  // namespace poise
