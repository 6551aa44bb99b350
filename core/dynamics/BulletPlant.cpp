#include "dynamics/BulletPlant.h"

#include <btBulletDynamicsCommon.h>

#include <stdexcept>
#include <string>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

namespace sa {

namespace {
// A point mass has no rotational inertia; a tiny positive one keeps Bullet's
// articulated inertias well formed while changing M by ~1e-12 relative.
constexpr btScalar kPointInertia = 1e-12;
// Bullet clamps every joint rate to 100 rad/s by default (docs/model.md §2); the real arm has no
// such limit.
constexpr btScalar kNoVelocityLimit = BT_LARGE_FLOAT;
// The arm swings in the x–y plane with y up. q is measured from the upward vertical with the tip
// at (l sin q, l cos q): positive q turns +y towards +x, a rotation about −z.
const btVector3 kJointAxis(0, 0, -1);
}  // namespace

struct BulletPlant::World {
    btDefaultCollisionConfiguration config;
    btCollisionDispatcher dispatcher{&config};
    btDbvtBroadphase broadphase;
    btMultiBodyConstraintSolver solver;
    btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
    std::unique_ptr<btMultiBody> body;
    // Scratch space for computeAccelerationsArticulatedBodyAlgorithmMultiDof.
    btAlignedObjectArray<btScalar> scratchR;
    btAlignedObjectArray<btVector3> scratchV;
    btAlignedObjectArray<btMatrix3x3> scratchM;

    ~World() {
        if (body) world.removeMultiBody(body.get());
    }

    void setState(const ArmState& x) {
        // Bullet's revolute angles are relative: θ1 = q1, θ2 = q2 − q1 (docs/model.md §2).
        body->setJointPos(0, x.q(0));
        body->setJointPos(1, x.q(1) - x.q(0));
        body->setJointVel(0, x.dq(0));
        body->setJointVel(1, x.dq(1) - x.dq(0));
    }

    [[nodiscard]] ArmState state() const {
        const double th1 = body->getJointPos(0), th2 = body->getJointPos(1);
        const double w1 = body->getJointVel(0), w2 = body->getJointVel(1);
        return {Vec2(th1, th1 + th2), Vec2(w1, w1 + w2)};
    }

    // One semi-implicit Euler step of h, as btMultiBodyDynamicsWorld::stepSimulation(h, 0)
    // takes it for a lone multibody without colliders or constraints, in the same order
    // and with the same calls: gravity on each link, the articulated-body algorithm (which
    // adds h·q̈ to the velocities), the forces cleared, no constraint impulse, then the
    // joint angles stepped with the new velocities. Collision detection, islands and
    // activation, which have nothing to act on here, are left out (docs/model.md §2).
    void step(double h) {
        btMultiBody& b = *body;
        b.clearConstraintForces();
        const btVector3 g = world.getGravity();
        b.addBaseForce(g * b.getBaseMass());
        for (int j = 0; j < b.getNumLinks(); ++j) b.addLinkForce(j, g * b.getLinkMass(j));
        b.computeAccelerationsArticulatedBodyAlgorithmMultiDof(h, scratchR, scratchV, scratchM,
                                                               false, false, false);
        b.clearForcesAndTorques();
        b.processDeltaVeeMultiDof2();
        b.stepPositionsMultiDof(h);
    }

    void applyTorque(const Vec2& torque) {
        // Virtual work Γ·δq with q1 = θ1, q2 = θ1 + θ2: τ1 = Γ1 + Γ2, τ2 = Γ2.
        body->addJointTorque(0, torque(0) + torque(1));
        body->addJointTorque(1, torque(1));
    }
};

BulletPlant::BulletPlant(const ArmParams& arm, int substeps, bool rk4)
    : arm_(arm), substeps_(substeps), rk4_(rk4), w_(std::make_unique<World>()) {
    validate(PlantParams{.substeps = substeps, .bulletRK4 = rk4}, "plant");
    build();
}

BulletPlant::~BulletPlant() = default;

void BulletPlant::build() {
    if (w_->body) w_->world.removeMultiBody(w_->body.get());
    w_->world.setGravity(btVector3(0, -arm_.g, 0));

    // A fixed base at the shoulder; its mass and inertia play no part.
    auto body = std::make_unique<btMultiBody>(2, 1.0, btVector3(1, 1, 1), true, false);
    const btVector3 inertia(kPointInertia, kPointInertia, kPointInertia);
    const btVector3 zero(0, 0, 0);
    // Each link's COM is its tip mass, so the elbow pivot sits at link 1's COM and the
    // pivot-to-COM offset is the link vector (pointing up at θ = 0).
    body->setupRevolute(0, arm_.m1, inertia, -1, btQuaternion::getIdentity(), kJointAxis, zero,
                        btVector3(0, arm_.l1, 0), true);
    body->setupRevolute(1, arm_.m2, inertia, 0, btQuaternion::getIdentity(), kJointAxis, zero,
                        btVector3(0, arm_.l2, 0), true);
    body->finalizeMultiDof();
    // Bullet's defaults that would bend the dynamics (docs/model.md §2).
    body->setLinearDamping(0);
    body->setAngularDamping(0);
    body->setCanSleep(false);
    body->setMaxCoordinateVelocity(kNoVelocityLimit);
    body->setHasSelfCollision(false);
    // Bullet 3.24's RK4 path (btMultiBodyDynamicsWorld::solveExternalForces) evaluates the
    // articulated-body algorithm at the four stages; checked to fourth order against our RK4.
    body->useRK4Integration(rk4_);

    w_->body = std::move(body);
    w_->world.addMultiBody(w_->body.get());
}

void BulletPlant::reset(const ArmState& x) {
    w_->body->clearForcesAndTorques();
    w_->setState(x);
}

void BulletPlant::advance(const Vec2& torque, double dt) {
    // Bullet's RK4 lives in the world's pipeline; its Euler step is taken directly.
    if (rk4_) {
        advanceThroughWorld(torque, dt);
        return;
    }
    const double h = dt / substeps_;
    for (int i = 0; i < substeps_; ++i) {
        // Joint torques are cleared after every internal step: apply them before each one.
        applyTorque(torque);
        w_->step(h);
    }
}

void BulletPlant::advanceThroughWorld(const Vec2& torque, double dt) {
    const double h = dt / substeps_;
    for (int i = 0; i < substeps_; ++i) {
        applyTorque(torque);
        // maxSubSteps = 0: exactly one internal step of h (the defaults would step 1/60 s).
        w_->world.stepSimulation(h, 0);
    }
}

void BulletPlant::applyTorque(const Vec2& torque) {
    w_->applyTorque(torque);
    if (!friction_.active()) return;
    // Each joint's friction against its own (relative) rate θ̇ⱼ, as a joint torque.
    for (int j = 0; j < 2; ++j)
        w_->body->addJointTorque(j, friction_.torque(w_->body->getJointVel(j)));
}

void BulletPlant::stepMultiBody(double h) {
    w_->step(h);
}

void BulletPlant::stepWorld(double h) {
    w_->world.stepSimulation(h, 0);
}

ArmState BulletPlant::state() const {
    return w_->state();
}

std::vector<double> BulletPlant::saveState() const {
    // Bullet's own numbers, not the absolute angles: q2 − q1 would not give θ2 back to the bit.
    const btMultiBody& b = *w_->body;
    std::vector<double> out(kSavedNumbers);
    out[0] = b.getJointPos(0);
    out[1] = b.getJointPos(1);
    const btScalar* v = b.getVelocityVector();  // base ω, base v, then θ̇1, θ̇2
    for (int i = 0; i < 8; ++i) out[static_cast<std::size_t>(2 + i)] = v[i];
    return out;
}

void BulletPlant::loadState(std::span<const double> state) {
    if (state.size() != kSavedNumbers)
        throw std::invalid_argument("bullet plant: a state of " + std::to_string(state.size()) +
                                    " numbers, expected " + std::to_string(kSavedNumbers));
    btMultiBody& b = *w_->body;
    b.clearForcesAndTorques();
    b.clearConstraintForces();
    b.setJointPos(0, state[0]);  // also recomputes the link's cached rotation and offset
    b.setJointPos(1, state[1]);
    b.setBaseOmega(btVector3(state[2], state[3], state[4]));
    b.setBaseVel(btVector3(state[5], state[6], state[7]));
    b.setJointVel(0, state[8]);
    b.setJointVel(1, state[9]);
}

void BulletPlant::setArm(const ArmParams& p) {
    const std::vector<double> x = saveState();
    arm_ = p;
    build();
    loadState(x);
}

std::pair<Vec2, Vec2> BulletPlant::massPositions() const {
    // Each link's COM is its tip mass; the link frames are cached at the current joint angles.
    const btVector3 elbow = w_->body->localPosToWorld(0, btVector3(0, 0, 0));
    const btVector3 tip = w_->body->localPosToWorld(1, btVector3(0, 0, 0));
    return {Vec2(elbow.x(), elbow.y()), Vec2(tip.x(), tip.y())};
}

Vec2 BulletPlant::articulatedAcceleration(const ArmState& x, const Vec2& torque) {
    const ArmState saved = state();
    btMultiBody& b = *w_->body;
    w_->setState(x);
    w_->applyTorque(torque);
    // The world adds gravity as a force on each link COM; do the same by hand here.
    const btVector3 g = w_->world.getGravity();
    for (int j = 0; j < b.getNumLinks(); ++j) b.addLinkForce(j, g * b.getLinkMass(j));
    // dt = 0: compute q̈ only, leave the velocities alone.
    b.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0, w_->scratchR, w_->scratchV,
                                                           w_->scratchM, false, false, false);
    // Output layout: Y (dofs), then 6 base accelerations, then the joint accelerations θ̈.
    const btScalar* thdd = &w_->scratchR[b.getNumDofs() + 6];
    const Vec2 qdd(thdd[0], thdd[0] + thdd[1]);
    b.clearForcesAndTorques();
    w_->setState(saved);
    return qdd;
}

}  // namespace sa
