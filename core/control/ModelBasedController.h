#pragma once
/// @file ModelBasedController.h
/// The shell every shipped law shares: its kind, its gains and the nominal model its
/// equivalent control runs on.

#include <memory>

#include "control/Controller.h"

namespace sa {

/// A law on a nominal model (M̂, Ĉ, Ĝ): holds the model, takes new gains whole and
/// reports its kind. A law derives from it and writes compute() only.
class ModelBasedController : public Controller {
  public:
    void setParams(const ControlParams& p) override { params_ = p; }
    /// Throws std::invalid_argument when there is no model.
    void setModel(std::shared_ptr<const NominalModel> model) override;
    [[nodiscard]] ControllerKind kind() const override { return kind_; }

  protected:
    /// Throws std::invalid_argument when there is no model.
    ModelBasedController(ControllerKind kind, const ControlParams& p,
                         std::shared_ptr<const NominalModel> model);

    [[nodiscard]] const ControlParams& params() const { return params_; }
    [[nodiscard]] const NominalModel& model() const { return *model_; }

  private:
    ControllerKind kind_;
    ControlParams params_;
    std::shared_ptr<const NominalModel> model_;
};

}  // namespace sa
