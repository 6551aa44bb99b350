#pragma once
/// @file BulletPlant.h
/// The arm simulated by Bullet's Featherstone multibody (btMultiBody, double precision).

#include <memory>
#include <string_view>
#include <utility>

#include "dynamics/ArmParams.h"
#include "dynamics/Plant.h"

namespace sa {

/// Two revolute links with point masses at their tips: a btMultiBody in a
/// btMultiBodyDynamicsWorld (docs/model.md §2). Bullet's joint angles are relative
/// (θ1 = q1, θ2 = q2 − q1); this class converts to and from the paper's absolute
/// coordinates. Bullet's integrator is semi-implicit Euler (first order) unless `rk4`
/// selects btMultiBody's own RK4 integration (useRK4Integration: fourth order, about ten
/// times the cost per step); `substeps` internal steps are taken per advance(). The Euler
/// step calls the multibody's own step functions in the order the world's stepSimulation
/// does, without the world's collision pipeline, which has nothing to act on here; its
/// result is the world's to the last bit (test_bullet_plant).
/// Bullet stays an implementation detail: this header includes none of it.
class BulletPlant final : public Plant {
  public:
    /// Throws ValidationError ("plant.substeps") unless 1 ≤ substeps ≤ 100.
    explicit BulletPlant(const ArmParams& arm, int substeps = 1, bool rk4 = false);
    ~BulletPlant() override;
    BulletPlant(const BulletPlant&) = delete;
    BulletPlant& operator=(const BulletPlant&) = delete;

    void reset(const ArmState& x) override;
    /// Applies the joint torques before every internal step (Bullet clears them after each).
    void advance(const Vec2& torque, double dt) override;
    /// advance() through the world's whole btMultiBodyDynamicsWorld::stepSimulation: what
    /// RK4 takes, and the reference the direct Euler step is tested against.
    void advanceThroughWorld(const Vec2& torque, double dt);
    [[nodiscard]] ArmState state() const override;
    /// Numbers of saveState(): Bullet's relative joint angles θ1, θ2, then btMultiBody's whole
    /// velocity vector (the fixed base's ω and v, then θ̇1, θ̇2). Between two steps Bullet keeps
    /// nothing else that the next step reads (docs/model.md §9).
    static constexpr std::size_t kSavedNumbers = 10;
    [[nodiscard]] std::vector<double> saveState() const override;
    /// Puts those numbers back exactly and clears the applied forces.
    void loadState(std::span<const double> state) override;
    /// Rebuilds the multibody with the new parameters at the current state (saveState's, exact).
    void setArm(const ArmParams& p) override;
    /// Friction as joint torques from the joint rates at the start of each internal step,
    /// added to the applied ones (explicit, as Bullet treats every applied torque).
    void setFriction(const FrictionParams& f) override { friction_ = JointFriction(f); }
    /// "bullet", or "bullet (RK4)" with Bullet's RK4 integration.
    [[nodiscard]] std::string_view name() const override {
        return rk4_ ? "bullet (RK4)" : "bullet";
    }

    /// Joint accelerations q̈ (absolute coordinates) that Bullet's articulated-body
    /// algorithm gives at x under Γ, without integrating; the plant's state is unchanged.
    /// For testing Bullet's dynamics against ArmModel::acceleration.
    [[nodiscard]] Vec2 articulatedAcceleration(const ArmState& x, const Vec2& torque);

    /// Where Bullet places the two point masses (elbow, tip) in the arm's x–y plane, m.
    /// Joint-space dynamics are blind to a mirrored rotation sense; these positions are not.
    [[nodiscard]] std::pair<Vec2, Vec2> massPositions() const;

    /// One bare Euler step of h as advance() takes it, no torque applied: the physics
    /// engine's own cost per step, the floor `slidingarm bench` measures.
    void stepMultiBody(double h);
    /// One bare btMultiBodyDynamicsWorld::stepSimulation(h, 0) of this world, no torque
    /// applied: what the world's pipeline costs on top (`slidingarm bench`).
    void stepWorld(double h);

    [[nodiscard]] const ArmParams& arm() const { return arm_; }
    [[nodiscard]] int substeps() const { return substeps_; }
    [[nodiscard]] bool usesRK4() const { return rk4_; }

  private:
    struct World;
    void build();

    void applyTorque(const Vec2& torque);

    ArmParams arm_;
    JointFriction friction_;
    int substeps_;
    bool rk4_;
    std::unique_ptr<World> w_;
};

}  // namespace sa
