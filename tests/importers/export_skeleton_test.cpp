// The export stage (units baked or kept, root motion) and what the glTF writer makes of it:
// every joint lands where the source put it, in metres, whatever the mode; the root bone sits
// on the floor under the hips; in place takes off exactly the straight-line travel; every
// file has a skin, and skinned meshes deform the same with the units baked.
#include <gtest/gtest.h>

#include <cstring>

#include "poise/importers/bone_map.hpp"
#include "poise/importers/export_skeleton.hpp"
#include "poise/importers/gltf_export.hpp"
#include "poise/importers/import.hpp"
#include "poise/importers/retarget.hpp"
#include "poise/json_value.hpp"
#include "test_paths.hpp"

using namespace poise;

namespace {

struct Fixture {
  SourceScene scene;
  SourceClip clip;
  RetargetResult rt;
  std::vector<BoneTransform> locals;
  int hips = -1;
};

Fixture defaultSetup() {
  Fixture s;
  s.scene = readScene(defaultClip());
  s.clip = sampleClip(s.scene);
  s.rt = retarget(s.clip, detectBoneMap(s.scene.skeleton, s.scene.is_joint));
  s.locals = sourcePoseFromRig(s.clip, s.rt, s.rt.reference);
  s.hips = s.clip.skeleton.find("Hips");
  return s;
}

// The same motion as if the file were Z up: file space turned so that to_rig_space has an up
// rotation (as a Z-up FBX has), which the stage must put on the roots or on poise_units.
Fixture zUpSetup() {
  Fixture s = defaultSetup();
  const Eigen::Quaterniond up(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()));  // file -> rig
  s.clip.to_rig_space = Eigen::Affine3d(Eigen::Scaling(s.clip.unit_scale)) * Eigen::Affine3d(up);
  const size_t nb = s.clip.skeleton.bones.size();
  auto turn = [&](BoneTransform& l) {  // the root's transform in Z-up file space
    l.translation = up.conjugate() * l.translation;
    l.rotation = up.conjugate() * l.rotation;
  };
  for (size_t b = 0; b < nb; ++b) {
    if (s.clip.skeleton.bones[b].parent >= 0) continue;
    turn(s.clip.skeleton.bones[b].rest);
    for (size_t f = 0; f * nb < s.locals.size(); ++f) turn(s.locals[f * nb + b]);
  }
  return s;
}

// World transforms in rig space straight from the file-space locals: the reference.
std::vector<Eigen::Affine3d> sourceWorld(const SourceClip& clip, const std::vector<BoneTransform>& locals, int f) {
  const size_t nb = clip.skeleton.bones.size();
  std::vector<Eigen::Affine3d> w(nb);
  for (size_t b = 0; b < nb; ++b) {
    const int p = clip.skeleton.bones[b].parent;
    w[b] = (p < 0 ? clip.to_rig_space : w[p]) * locals[f * nb + b].matrix();
  }
  return w;
}

ExportSkeletonOptions optionsFor(const Fixture& s, RootMotion mode, bool keep) {
  ExportSkeletonOptions o;
  o.root_motion = mode;
  o.keep_units = keep;
  o.hips_bone = s.hips;
  o.floor_height = -s.rt.ground_offset;
  return o;
}

JsonValue glbJson(const std::string& glb) {
  uint32_t length = 0;
  EXPECT_GT(glb.size(), 20u);
  std::memcpy(&length, glb.data() + 12, 4);
  return JsonValue::parse(glb.substr(20, length));
}

}  // namespace

TEST(ExportSkeleton, BakedAndKeptUnitsPutEveryJointWhereTheSourceHasIt) {
  for (const Fixture& s : {defaultSetup(), zUpSetup()}) {
  ASSERT_GE(s.hips, 0);
  EXPECT_LT(s.clip.unit_scale, 0.5) << "the default clip is not in metres, so the units matter";
  const int frames = s.rt.reference.frames();
  for (bool keep : {false, true}) {
    const ExportSkeleton es = exportSkeleton(s.clip, s.locals, frames, s.rt.reference.dt(), optionsFor(s, RootMotion::Hips, keep));
    ASSERT_EQ(es.skeleton.bones.size(), s.clip.skeleton.bones.size());
    EXPECT_EQ(es.top_is_identity, !keep);
    EXPECT_NEAR(es.mesh_scale, keep ? 1.0 : s.clip.unit_scale, 1e-12);
    double worst = 0.0;
    for (int f : {0, frames / 2, frames - 1}) {
      const auto a = es.worldAt(f);
      const auto b = sourceWorld(s.clip, s.locals, f);
      for (size_t k = 0; k < a.size(); ++k) worst = std::max(worst, (a[k].translation() - b[k].translation()).norm());
    }
    EXPECT_LT(worst, 1e-9) << (keep ? "keep_units" : "baked");
    if (!keep) {
      // Metres in the joints: the hips' rest offset from its parent in metres.
      const int c = s.clip.skeleton.find("LeftUpLeg");
      ASSERT_GE(c, 0);
      EXPECT_NEAR(es.skeleton.bones[c].rest.translation.norm(), s.clip.skeleton.bones[c].rest.translation.norm() * s.clip.unit_scale, 1e-12);
    }
  }
  }
}

TEST(ExportSkeleton, RootBoneSitsOnTheFloorUnderTheHipsAndChangesNoJoint) {
  for (const Fixture& s : {defaultSetup(), zUpSetup()}) {
  const int frames = s.rt.reference.frames();
  const double dt = s.rt.reference.dt();
  const ExportSkeleton hips = exportSkeleton(s.clip, s.locals, frames, dt, optionsFor(s, RootMotion::Hips, false));
  for (bool keep : {false, true}) {
    const ExportSkeleton es = exportSkeleton(s.clip, s.locals, frames, dt, optionsFor(s, RootMotion::RootBone, keep));
    ASSERT_EQ(es.skeleton.bones.size(), s.clip.skeleton.bones.size() + 1);
    EXPECT_EQ(es.skeleton.bones[0].name, "root");
    EXPECT_EQ(es.skeleton.bones[0].parent, -1);
    EXPECT_EQ(es.written_of_source[s.hips], s.hips + 1);
    const auto rest = es.restWorld();
    EXPECT_LT(rest[0].translation().norm(), 1e-12) << "the root's rest is the origin";
    double worst = 0.0, travel = 0.0;
    const Eigen::Vector3d start = es.worldAt(0)[0].translation();
    for (int f = 0; f < frames; ++f) {
      const auto a = es.worldAt(f);
      const auto b = hips.worldAt(f);
      for (size_t k = 0; k < b.size(); ++k) worst = std::max(worst, (a[k + 1].translation() - b[k].translation()).norm());
      const Eigen::Vector3d root = a[0].translation(), hp = b[s.hips].translation();
      EXPECT_NEAR(root.y(), -s.rt.ground_offset, 1e-9) << "on the floor at frame " << f;
      EXPECT_NEAR(root.x(), hp.x(), 1e-9);
      EXPECT_NEAR(root.z(), hp.z(), 1e-9);
      // Only a heading: the root turns the up axis into itself (kept units: the root's frame
      // is under poise_units, so its world is the heading times poise_units').
      const Eigen::Vector3d up = (a[0] * es.top.matrix().inverse()).linear() * Eigen::Vector3d::UnitY();
      EXPECT_LT((up.normalized() - Eigen::Vector3d::UnitY()).norm(), 1e-9);
      travel = std::max(travel, (root - start).norm());
    }
    EXPECT_LT(worst, 1e-9) << "every source joint keeps its world position";
    EXPECT_GT(travel, 0.3) << "the jump travels, and the root carries it";
  }
  }
}

TEST(ExportSkeleton, InPlaceTakesOffTheStraightLineTravelOnly) {
  const Fixture s = defaultSetup();
  const int frames = s.rt.reference.frames();
  const ExportSkeleton hips = exportSkeleton(s.clip, s.locals, frames, s.rt.reference.dt(), optionsFor(s, RootMotion::Hips, false));
  const ExportSkeleton es = exportSkeleton(s.clip, s.locals, frames, s.rt.reference.dt(), optionsFor(s, RootMotion::InPlace, false));
  ASSERT_EQ(es.skeleton.bones.size(), s.clip.skeleton.bones.size());
  ASSERT_EQ(es.removed_travel.size(), static_cast<size_t>(frames));
  const Eigen::Vector3d first = hips.worldAt(0)[s.hips].translation(), last = hips.worldAt(frames - 1)[s.hips].translation();
  Eigen::Vector3d line = last - first;
  line.y() = 0.0;
  EXPECT_GT(line.norm(), 0.3) << "the jump travels forward";
  const Eigen::Vector3d a0 = es.worldAt(0)[s.hips].translation(), a1 = es.worldAt(frames - 1)[s.hips].translation();
  EXPECT_LT(Eigen::Vector2d(a1.x() - a0.x(), a1.z() - a0.z()).norm(), 1e-9) << "first and last over the same spot";
  for (int f : {0, frames / 3, frames - 1}) {
    const auto a = es.worldAt(f);
    const auto b = hips.worldAt(f);
    const Eigen::Vector3d expected = line * (static_cast<double>(f) / (frames - 1));
    for (size_t k = 0; k < a.size(); ++k)
      EXPECT_LT((b[k].translation() - a[k].translation() - expected).norm(), 1e-9) << "bone " << k << " frame " << f;
  }
}

TEST(ExportSkeleton, RootMotionNamesParse) {
  RootMotion m = RootMotion::Hips;
  EXPECT_TRUE(parseRootMotion("root-bone", m) && m == RootMotion::RootBone);
  EXPECT_TRUE(parseRootMotion("in-place", m) && m == RootMotion::InPlace);
  EXPECT_TRUE(parseRootMotion("hips", m) && m == RootMotion::Hips);
  EXPECT_FALSE(parseRootMotion("root", m));
  EXPECT_STREQ(rootMotionName(RootMotion::InPlace), "in-place");
}

// A bone-only source gets a mesh-less skin over every bone whose inverse bind matrices undo
// the rest pose; baked units leave no scaled node, kept units put it back as node 0.
TEST(ExportSkeleton, BoneOnlyExportCarriesASkinOverEveryBone) {
  const Fixture s = defaultSetup();
  const size_t nb = s.clip.skeleton.bones.size();
  for (bool keep : {false, true}) {
    GltfExportOptions o;
    o.skeleton = optionsFor(s, RootMotion::Hips, keep);
    const std::string glb = gltfBinary(&s.scene, s.clip, s.locals, s.rt.reference.frames(), s.rt.reference.dt(), o);
    const JsonValue j = glbJson(glb);
    ASSERT_TRUE(j.has("skins"));
    ASSERT_EQ(j["skins"].items().size(), 1u);
    EXPECT_EQ(j["skins"][0]["joints"].items().size(), nb);
    EXPECT_FALSE(j.has("meshes"));
    bool scaled = false, units = false;
    for (const JsonValue& n : j["nodes"].items()) {
      units = units || n["name"].string() == "poise_units";
      scaled = scaled || n.has("scale");
    }
    EXPECT_EQ(units, keep);
    EXPECT_EQ(scaled, keep) << "baked: no scaled node anywhere";
    EXPECT_EQ(j["nodes"].items().size(), nb + (keep ? 1 : 0));
    // The skin's first matrix inverts its joint's rest world (metres).
    const int acc = static_cast<int>(j["skins"][0]["inverseBindMatrices"].number());
    const int view = static_cast<int>(j["accessors"][acc]["bufferView"].number());
    const size_t offset = static_cast<size_t>(j["bufferViews"][view]["byteOffset"].number());
    uint32_t json_len = 0;
    std::memcpy(&json_len, glb.data() + 12, 4);
    const char* bin = glb.data() + 20 + json_len + 8;
    const ExportSkeleton es = exportSkeleton(s.clip, s.locals, s.rt.reference.frames(), s.rt.reference.dt(), o.skeleton);
    const auto rest = es.restWorld();
    for (size_t k : {size_t{0}, nb / 2, nb - 1}) {
      float m[16];
      std::memcpy(m, bin + offset + 64 * k, 64);
      Eigen::Matrix4d ibm;
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) ibm(r, c) = m[c * 4 + r];
      EXPECT_LT((ibm * rest[k].matrix() - Eigen::Matrix4d::Identity()).cwiseAbs().maxCoeff(), 1e-5) << "joint " << k;
    }
  }
}

// Skinned meshes with the units baked: the same vertices, frame by frame, as with the units
// kept on a parent. CesiumMan is in metres, so the clip is given centimetre units here to
// make the baking do something.
TEST(ExportSkeleton, SkinnedMeshDeformsTheSameWithUnitsBaked) {
  POISE_REQUIRE_SHARED("CesiumMan.glb", path);
  const SourceScene scene = readScene(path);
  SourceClip clip = sampleClip(scene);
  clip.unit_scale = 0.01;
  clip.to_rig_space = Eigen::Affine3d(Eigen::Scaling(0.01)) * clip.to_rig_space;
  std::vector<std::vector<Eigen::Vector3d>> skinned[2];  // per mode: per sampled frame, vertices
  for (int keep = 0; keep < 2; ++keep) {
    GltfExportOptions o;
    o.skeleton.keep_units = keep != 0;
    const std::string out = std::string(POISE_TEST_OUT) + "/export/cesium_units_" + (keep ? "kept" : "baked") + ".glb";
    std::filesystem::create_directories(std::filesystem::path(out).parent_path());
    writeOutputFile(out, gltfBinary(&scene, clip, clip.local, clip.frames, 1.0 / clip.rate, o), {}, "test");
    const SourceScene back = readScene(out);
    const SourceClip bc = sampleClip(back);
    for (int t : {0, clip.frames / 2, clip.frames - 1}) {
      const auto world = bc.worldAt(t);
      std::vector<Eigen::Vector3d> vs;
      for (const SourceMesh& m : back.meshes)
        for (size_t v = 0; v < m.positions.size(); v += 11) {
          Eigen::Vector3d p = Eigen::Vector3d::Zero();
          const auto& w = m.vertex_weights[v];
          for (int k = 0; k < 4; ++k)
            if (w[k] > 0.0f)
              p += w[k] * (world[m.joints[m.vertex_joints[v][k]]] *
                           (Eigen::Affine3d(m.inverse_bind[m.vertex_joints[v][k]]) * m.positions[v].cast<double>()));
          vs.push_back(p);
        }
      skinned[keep].push_back(vs);
    }
  }
  ASSERT_EQ(skinned[0].size(), skinned[1].size());
  double worst = 0.0, extent = 0.0;
  size_t n = 0;
  for (size_t t = 0; t < skinned[0].size(); ++t) {
    ASSERT_EQ(skinned[0][t].size(), skinned[1][t].size());
    for (size_t v = 0; v < skinned[0][t].size(); ++v, ++n) {
      worst = std::max(worst, (skinned[0][t][v] - skinned[1][t][v]).norm());
      extent = std::max(extent, skinned[1][t][v].norm());
    }
  }
  std::printf("[units] CesiumMan at 1 cm per unit: %zu skinned vertex samples, worst %.3g mm apart (extent %.3g m)\n", n,
              1000.0 * worst, extent);
  EXPECT_GT(n, 100u);
  EXPECT_GT(extent, 0.005) << "the figure is there (1.5 m tall at 1 cm per unit: about 15 mm)";
  EXPECT_LT(worst, 1e-6);
}

// What the file holds is Poise's own world transforms of every bone (the stage's), in every
// mode: read back through Poise's importer, each bone within a micrometre at three frames.
// (blender.gltf_import then checks Blender's bone heads against the file.)
TEST(ExportSkeleton, TheFileHoldsTheStagesWorldTransformsOfEveryBone) {
  const Fixture s = defaultSetup();
  const int frames = s.rt.reference.frames();
  for (RootMotion mode : {RootMotion::Hips, RootMotion::RootBone, RootMotion::InPlace})
    for (bool keep : {false, true}) {
      GltfExportOptions o;
      o.skeleton = optionsFor(s, mode, keep);
      const std::string glb = gltfBinary(&s.scene, s.clip, s.locals, frames, s.rt.reference.dt(), o);
      const SourceClip back = importClipFromMemory(glb.data(), glb.size(), "glb");
      const ExportSkeleton es = exportSkeleton(s.clip, s.locals, frames, s.rt.reference.dt(), o.skeleton);
      ASSERT_EQ(back.frames, frames);
      double worst = 0.0;
      size_t compared = 0;
      for (int f : {0, frames / 2, frames - 1}) {
        const auto a = back.worldAt(f);
        const auto b = es.worldAt(f);
        for (size_t k = 0; k < es.skeleton.bones.size(); ++k) {
          const int at = back.skeleton.find(es.skeleton.bones[k].name);
          ASSERT_GE(at, 0) << es.skeleton.bones[k].name;
          worst = std::max(worst, (a[at].translation() - b[k].translation()).norm());
          ++compared;
        }
      }
      EXPECT_GT(compared, 100u);
      EXPECT_LT(worst, 1e-6) << rootMotionName(mode) << (keep ? " kept" : " baked");
    }
}
