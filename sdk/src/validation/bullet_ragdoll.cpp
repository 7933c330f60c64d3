// The only file that includes Bullet. Built against Debian's bullet-float64 (the pkg-config
// package defines BT_USE_DOUBLE_PRECISION): the optimizer works in doubles and the tracking
// errors we report are millimetres over several cycles; docs/ragdoll.md says why, and
// bulletPrecisionCheck() catches a header/library mismatch.
#include "validation/bullet_ragdoll.hpp"

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "poise/error.hpp"

static_assert(sizeof(btScalar) == sizeof(double),
              "Poise's ragdoll is built for bullet-float64 (BT_USE_DOUBLE_PRECISION): see docs/ragdoll.md");

namespace poise {

int bulletScalarBytes() { return static_cast<int>(sizeof(btScalar)); }

std::string bulletPrecisionCheck() {
  // btBoxShape::getAabb runs inside the library: with a library of the other precision it
  // reads and writes btVector3s of the wrong size and the numbers come back wrong.
  btBoxShape box(btVector3(0.5, 1.5, 2.5));
  btTransform at;
  at.setIdentity();
  at.setOrigin(btVector3(1.0, 2.0, 3.0));
  btVector3 lo(0, 0, 0), hi(0, 0, 0);
  box.getAabb(at, lo, hi);
  const btVector3 want_lo(0.5, 0.5, 0.5), want_hi(1.5, 3.5, 5.5);
  if ((lo - want_lo).length() > 1e-9 || (hi - want_hi).length() > 1e-9)
    return "Bullet's library and headers disagree on btScalar (" + std::to_string(sizeof(btScalar) * 8) +
           "-bit headers): link bullet-float64 with BT_USE_DOUBLE_PRECISION, or bullet without it";
  return {};
}

}  // namespace poise

namespace poise::validation {

namespace {

btVector3 bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
btQuaternion bt(const Eigen::Quaterniond& q) { return btQuaternion(q.x(), q.y(), q.z(), q.w()); }
Eigen::Vector3d eig(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
Eigen::Quaterniond eig(const btQuaternion& q) { return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()); }

// Bullet wants a diagonal inertia: each link's Bullet frame is its body frame turned onto the
// principal axes of its inertia tensor.
struct PrincipalFrame {
  Eigen::Quaterniond rotation;  // Bullet frame in body frame
  Eigen::Vector3d moments;
};
PrincipalFrame principal(const Eigen::Matrix3d& inertia) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (inertia + inertia.transpose()));
  Eigen::Matrix3d axes = es.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  PrincipalFrame f;
  f.rotation = Eigen::Quaterniond(axes).normalized();
  f.moments = es.eigenvalues().cwiseMax(1e-9);
  return f;
}

// Collisions between links of the ragdoll that the table allows; everything else as usual.
// Checked in the dispatcher, which sees every pair before narrow phase: a broadphase filter
// would miss the pairs btDbvtBroadphase makes as soon as the colliders are added.
struct SelfCollisionTable {
  const btMultiBody* body = nullptr;
  std::array<std::array<bool, kLinkCount>, kLinkCount> allowed{};
  bool allows(const btCollisionObject* a, const btCollisionObject* b) const {
    auto* ca = btMultiBodyLinkCollider::upcast(a);
    auto* cb = btMultiBodyLinkCollider::upcast(b);
    if (ca && cb && ca->m_multiBody == body && cb->m_multiBody == body) return allowed[ca->m_link + 1][cb->m_link + 1];
    return true;
  }
};

class RagdollDispatcher : public btCollisionDispatcher {
 public:
  RagdollDispatcher(btCollisionConfiguration* config, const SelfCollisionTable* table)
      : btCollisionDispatcher(config), table_(table) {}
  bool needsCollision(const btCollisionObject* a, const btCollisionObject* b) override {
    return table_->allows(a, b) && btCollisionDispatcher::needsCollision(a, b);
  }

 private:
  const SelfCollisionTable* table_;
};

struct TouchCount : btCollisionWorld::ContactResultCallback {
  int touching = 0;
  btScalar addSingleResult(btManifoldPoint& p, const btCollisionObjectWrapper*, int, int, const btCollisionObjectWrapper*,
                           int, int) override {
    if (p.getDistance() < 0.01) ++touching;  // within 1 cm at rest counts as touching
    return 0;
  }
};

}  // namespace

struct BulletRagdoll::Impl {
  // Declared in construction order; ~Impl takes everything out of the world first.
  SelfCollisionTable filter;
  btDefaultCollisionConfiguration config;
  RagdollDispatcher dispatcher{&config, &filter};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;  // indexed by link
  std::unique_ptr<btStaticPlaneShape> ground_shape;
  btCollisionObject ground;
  std::array<PrincipalFrame, kLinkCount> frames;
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btMatrix3x3> scratch_m;
  int self_pairs = 0;

  ~Impl() {
    for (auto& c : colliders)
      if (c) world.removeCollisionObject(c.get());
    world.removeCollisionObject(&ground);
    if (body) world.removeMultiBody(body.get());
  }

  void updateTransforms() {
    body->forwardKinematics(scratch_q, scratch_v);
    body->updateCollisionObjectWorldTransforms(scratch_q, scratch_v);
  }
};

BulletRagdoll::BulletRagdoll(const Rig& rig, const PhysicsSettings& physics, const RagdollOptions& options,
                             const LinkTrajectory* motion)
    : impl_(std::make_unique<Impl>()) {
  if (const std::string bad = bulletPrecisionCheck(); !bad.empty()) throw Error(ErrorCode::Internal, bad);
  if (static_cast<int>(rig.links.size()) != kLinkCount || static_cast<int>(rig.joints.size()) != kJointCount)
    throw Error(ErrorCode::InvalidArgument, "ragdoll: the rig must have 20 links and 19 joints");
  Impl& m = *impl_;
  for (int l = 0; l < kLinkCount; ++l) m.frames[l] = principal(rig.links[l].inertia);

  m.body = std::make_unique<btMultiBody>(kJointCount, rig.links[kPelvis].mass, bt(m.frames[kPelvis].moments),
                                         /*fixedBase=*/false, /*canSleep=*/false);
  for (int j = 0; j < kJointCount; ++j) {
    const RigJoint& joint = rig.joints[j];
    const PrincipalFrame& pc = m.frames[joint.child];
    const PrincipalFrame& pp = m.frames[joint.parent];
    // At rest every body frame is aligned with the world, so the child's Bullet frame sits in
    // the parent's turned by pp^-1 pc; Bullet wants the rotation of parent vectors into the child.
    const Eigen::Quaterniond parent_to_child = pc.rotation.conjugate() * pp.rotation;
    m.body->setupSpherical(j, rig.links[joint.child].mass, bt(pc.moments), joint.parent - 1, bt(parent_to_child),
                           bt(pp.rotation.conjugate() * joint.anchor_parent),
                           bt(pc.rotation.conjugate() * (-joint.anchor_child)), /*disableParentCollision=*/true);
  }
  m.body->finalizeMultiDof();
  m.body->setLinearDamping(0.0);   // Bullet's default 0.04 would be a force the optimizer never saw
  m.body->setAngularDamping(0.0);
  m.body->setMaxCoordinateVelocity(1e3);
  m.body->setUseGyroTerm(true);
  m.body->setHasSelfCollision(options.self_collision);
  m.world.addMultiBody(m.body.get());
  m.world.setGravity(bt(physics.gravity));
  m.world.getSolverInfo().m_numIterations = std::max(1, options.solver_iterations);

  m.colliders.resize(kLinkCount);
  for (int l = 0; l < kLinkCount; ++l) {
    const Shape& s = rig.links[l].shape;
    std::unique_ptr<btConvexInternalShape> convex;
    if (s.kind == Shape::Kind::Box) {
      auto box = std::make_unique<btBoxShape>(bt(0.5 * s.size));
      // The default 4 cm margin is larger than a foot box's half height.
      box->setMargin(std::min(0.004, 0.2 * 0.5 * s.size.minCoeff()));
      convex = std::move(box);
    } else {
      const double radius = s.size.y();
      convex = std::make_unique<btCapsuleShapeX>(radius, std::max(0.0, s.size.x() - 2.0 * radius));
    }
    auto compound = std::make_unique<btCompoundShape>();
    btTransform local;
    local.setIdentity();
    local.setRotation(bt(m.frames[l].rotation.conjugate() * s.orientation));
    compound->addChildShape(local, convex.get());
    auto collider = std::make_unique<btMultiBodyLinkCollider>(m.body.get(), l - 1);
    collider->setCollisionShape(compound.get());
    collider->setFriction(physics.friction);  // Bullet multiplies the two; the ground's is 1
    collider->setRestitution(0.0);
    // Owned before the world sees them: nothing can free an object the world holds.
    m.shapes.push_back(std::move(convex));
    m.shapes.push_back(std::move(compound));
    m.colliders[l] = std::move(collider);
    btMultiBodyLinkCollider* added = m.colliders[l].get();
    m.world.addCollisionObject(added, btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
    if (l == kPelvis)
      m.body->setBaseCollider(added);
    else
      m.body->getLink(l - 1).m_collider = added;
  }
  m.ground_shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 1, 0), 0.0);
  m.ground.setCollisionShape(m.ground_shape.get());
  m.ground.setFriction(1.0);
  m.ground.setRestitution(0.0);
  m.world.addCollisionObject(&m.ground, btBroadphaseProxy::StaticFilter,
                             btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);

  // Self-collision table: never parent and child; never a pair already touching at rest or in
  // any frame of the motion to play (the rig's shapes are not made to clear each other).
  m.filter.body = m.body.get();
  for (int a = 0; a < kLinkCount; ++a)
    for (int b = 0; b < kLinkCount; ++b)
      m.filter.allowed[a][b] = options.self_collision && a != b && rig.links[a].parent != b && rig.links[b].parent != a;
  auto excludeTouching = [&](const JointPose& pose) {
    RagdollState s;
    s.pose = pose;
    setState(s);
    for (int a = 0; a < kLinkCount; ++a)
      for (int b = a + 1; b < kLinkCount; ++b) {
        if (!m.filter.allowed[a][b]) continue;
        btVector3 lo_a, hi_a, lo_b, hi_b;  // the exact test only where the boxes around them meet
        m.colliders[a]->getCollisionShape()->getAabb(m.colliders[a]->getWorldTransform(), lo_a, hi_a);
        m.colliders[b]->getCollisionShape()->getAabb(m.colliders[b]->getWorldTransform(), lo_b, hi_b);
        const btVector3 reach(0.01, 0.01, 0.01);
        if (!TestAabbAgainstAabb2(lo_a - reach, hi_a + reach, lo_b, hi_b)) continue;
        TouchCount touch;
        m.world.contactPairTest(m.colliders[a].get(), m.colliders[b].get(), touch);
        if (touch.touching > 0) m.filter.allowed[a][b] = m.filter.allowed[b][a] = false;
      }
  };
  if (options.self_collision) {
    JointPose rest;
    rest.root_position = rig.links[kPelvis].rest_com;
    rest.rotation.assign(kJointCount, Eigen::Quaterniond::Identity());
    excludeTouching(rest);
    if (motion)
      for (int t = 0; t < motion->frames(); ++t) excludeTouching(jointPoseFromLinks(rig, motion->frame(t)));
  }
  for (int a = 0; a < kLinkCount; ++a)
    for (int b = a + 1; b < kLinkCount; ++b) m.self_pairs += m.filter.allowed[a][b] ? 1 : 0;
}

BulletRagdoll::~BulletRagdoll() = default;

int BulletRagdoll::selfCollisionPairs() const { return impl_->self_pairs; }

void BulletRagdoll::setState(const RagdollState& s) {
  Impl& m = *impl_;
  const Eigen::Quaterniond base = (s.pose.root_orientation * m.frames[kPelvis].rotation).normalized();
  m.body->setBasePos(bt(s.pose.root_position));
  m.body->setWorldToBaseRot(bt(base.conjugate()));
  m.body->setBaseVel(bt(s.root_velocity));
  m.body->setBaseOmega(bt(s.root_omega));
  for (int j = 0; j < kJointCount; ++j) {
    const Eigen::Quaterniond& pc = m.frames[j + 1].rotation;
    // Bullet's joint rotation is the child's rotation in its own rest frame, in its own axes.
    const Eigen::Quaterniond r = (pc.conjugate() * s.pose.rotation[j] * pc).normalized();
    const double q[4] = {r.x(), r.y(), r.z(), r.w()};
    m.body->setJointPosMultiDof(j, q);
    const Eigen::Vector3d w =
        s.joint_omega.empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(pc.conjugate() * s.joint_omega[j]);
    const double qd[3] = {w.x(), w.y(), w.z()};
    m.body->setJointVelMultiDof(j, qd);
  }
  m.updateTransforms();
}

RagdollState BulletRagdoll::state() const {
  const Impl& m = *impl_;
  RagdollState s;
  s.pose.root_position = eig(m.body->getBasePos());
  s.pose.root_orientation =
      (eig(m.body->getWorldToBaseRot()).conjugate() * m.frames[kPelvis].rotation.conjugate()).normalized();
  s.root_velocity = eig(m.body->getBaseVel());
  s.root_omega = eig(m.body->getBaseOmega());
  s.pose.rotation.resize(kJointCount);
  s.joint_omega.resize(kJointCount);
  for (int j = 0; j < kJointCount; ++j) {
    const Eigen::Quaterniond& pc = m.frames[j + 1].rotation;
    const btScalar* q = m.body->getJointPosMultiDof(j);
    const btScalar* qd = m.body->getJointVelMultiDof(j);
    s.pose.rotation[j] = (pc * Eigen::Quaterniond(q[3], q[0], q[1], q[2]) * pc.conjugate()).normalized();
    s.joint_omega[j] = pc * Eigen::Vector3d(qd[0], qd[1], qd[2]);
  }
  return s;
}

RigPose BulletRagdoll::linkPoses() const {
  const Impl& m = *impl_;
  RigPose pose(kLinkCount);
  pose[kPelvis].p = eig(m.body->getBasePos());
  pose[kPelvis].q =
      (eig(m.body->getWorldToBaseRot()).conjugate() * m.frames[kPelvis].rotation.conjugate()).normalized();
  for (int l = 1; l < kLinkCount; ++l) {
    pose[l].p = eig(m.body->localPosToWorld(l - 1, btVector3(0, 0, 0)));
    btQuaternion to_world;
    m.body->localFrameToWorld(l - 1, btMatrix3x3::getIdentity()).getRotation(to_world);
    pose[l].q = (eig(to_world) * m.frames[l].rotation.conjugate()).normalized();
  }
  return pose;
}

Eigen::MatrixXd BulletRagdoll::jointInverseMass() {
  Impl& m = *impl_;
  // Refresh the articulated-body caches at this state (dt = 0 leaves the velocities alone),
  // then one column per joint degree of freedom.
  m.body->computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.0, m.scratch_r, m.scratch_v, m.scratch_m, false,
                                                               false, false);
  constexpr int n = 3 * kJointCount;
  Eigen::MatrixXd a(n, n);
  std::vector<btScalar> force(6 + n, 0.0), accel(6 + n, 0.0);
  for (int c = 0; c < n; ++c) {
    force[6 + c] = 1.0;
    m.body->calcAccelerationDeltasMultiDof(force.data(), accel.data(), m.scratch_r, m.scratch_v);
    force[6 + c] = 0.0;
    for (int r = 0; r < n; ++r) a(r, c) = accel[6 + r];
  }
  // From Bullet's principal frames to the children's body frames, block by block.
  Eigen::MatrixXd rot = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < kJointCount; ++j) rot.block<3, 3>(3 * j, 3 * j) = m.frames[j + 1].rotation.toRotationMatrix();
  return rot * a * rot.transpose();
}

void BulletRagdoll::step(double h, const std::vector<Eigen::Vector3d>& joint_torque) {
  Impl& m = *impl_;
  m.body->clearForcesAndTorques();
  for (int j = 0; j < kJointCount && j < static_cast<int>(joint_torque.size()); ++j) {
    // Bullet's spherical joint torque is in the child's (principal) frame.
    const Eigen::Vector3d t = m.frames[j + 1].rotation.conjugate() * joint_torque[j];
    const btScalar q[3] = {t.x(), t.y(), t.z()};
    m.body->addJointTorqueMultiDof(j, q);
  }
  m.world.stepSimulation(h, 0, h);
}

void BulletRagdoll::stepWithLinkTorque(double h, int link, int other, const Eigen::Vector3d& world_torque) {
  Impl& m = *impl_;
  m.body->clearForcesAndTorques();
  auto push = [&](int l, const btVector3& t) {
    if (l == kPelvis)
      m.body->addBaseTorque(t);
    else
      m.body->addLinkTorque(l - 1, t);
  };
  push(link, bt(world_torque));
  if (other >= 0) push(other, -bt(world_torque));
  m.world.stepSimulation(h, 0, h);
}

}  // namespace poise::validation
