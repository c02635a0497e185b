// The classic adaptive baseline that uses the model's structure: Slotine &
// Li, "On the adaptive control of robot manipulators", Int. J. Robotics
// Research 6(3), 1987, the passivity-based form. It knows the regressor Y
// (which terms the dynamics have), not the parameters' values under load;
// it starts from the payload-free model's θ and adapts them.
#pragma once

#include <memory>

#include "elbench/base/thread_scratch.hpp"
#include "elbench/control/controller_types.hpp"
#include "elbench/model/regressor.hpp"

namespace elbench::control {

/// Λ (1/s) and Kd (N·m·s/rad) per joint, Γ = diag(γ) over the p parameters
/// (one number for all, or a list of p), all > 0.
struct SlotineLiGains {
  SlotineLiGains(ParameterReader& g, int n, int parameters)
      : lambda(g.per_joint("Lambda", n, 5.0, Rule::positive)),
        kd(g.per_joint("Kd", n, 20.0, Rule::positive)),
        gamma(as_vector(g.scalar_or_list("gamma", parameters, 5.0, Rule::positive, "per parameter"))) {}
  Vector lambda, kd, gamma;

 private:
  static Vector as_vector(const std::vector<double>& v) { return Eigen::Map<const Vector>(v.data(), static_cast<Eigen::Index>(v.size())); }
};

/// q̇_r = q̇_d − Λe, q̈_r = q̈_d − Λė, s = ė + Λe = q̇ − q̇_r;
/// τ = Y(q, q̇, q̇_r, q̈_r) θ̂ − Kd s, θ̂̇ = −Γ Yᵀ s, θ̂(0) the model's θ at
/// the payload it is told (none by default). C in Y is taken at q̇ and
/// multiplies q̇_r: with Ṁ − 2C skew, V = ½sᵀMs + ½θ̃ᵀΓ⁻¹θ̃ gives
/// V̇ = −sᵀ(Kd + F_v)s when d = 0 and the model's structure is the plant's,
/// so s → 0 and θ̂ stays bounded (not θ̂ → θ: that needs persistent
/// excitation). No projection, no σ-modification: the 1987 law. No bound
/// in its design, so no precondition and no domain: its verdict is what it is.
template <int N>
class SlotineLi final : public Controller {
 public:
  SlotineLi(const SlotineLiGains& g, const ControllerContext& ctx)
      : lambda_(g.lambda), kd_(g.kd), gamma_(g.gamma), model_(ctx.model), regressor_(ctx.model->regressor()),
        theta0_(regressor_->parameters_at(ctx.payload.at(0.0))) {}

  std::string type() const override { return "slotine_li"; }
  int dofs() const override { return model_->dofs(); }
  int adaptive_size() const override { return regressor_->parameters(); }
  Vector z0() const override { return theta0_; }
  std::optional<Infeasibility> check_initial(const ControlInput&) const override { return std::nullopt; }

  ControlStatus evaluate(const ControlInput& in, ConstVecRef theta, VecRef tau, VecRef theta_rate) const override {
    const LocalVec<N> e = sized<N>(in.q) - sized<N>(in.q_ref), ed = sized<N>(in.qd) - sized<N>(in.qd_ref);
    const LocalVec<N> v = sized<N>(in.qd_ref) - lambda_.cwiseProduct(e);
    const LocalVec<N> a = sized<N>(in.qdd_ref) - lambda_.cwiseProduct(ed);
    const LocalVec<N> s = ed + lambda_.cwiseProduct(e);
    Matrix& y = scratch(dofs(), adaptive_size());
    regressor_->regressor(in.q, in.qd, v, a, y);
    LocalVec<N> torque(dofs());
    torque.noalias() = y * theta;  // into fixed storage: no temporary on the heap
    tau = torque - kd_.cwiseProduct(s);
    theta_rate.noalias() = y.transpose() * s;
    theta_rate.array() *= -gamma_.array();
    return ControlStatus::ok;
  }

 private:
  /// Y's storage, per thread: the law object serves every run at once.
  /// Resized only when a thread moves to a plant of another size.
  static Matrix& scratch(int rows, int cols) {
    Matrix& y = thread_scratch<Matrix>(static_cast<std::size_t>(rows), [] { return Matrix(); });
    if (y.rows() != rows || y.cols() != cols) y.resize(rows, cols);
    return y;
  }

  LocalVec<N> lambda_, kd_;
  Vector gamma_;
  std::shared_ptr<const model::Plant> model_;
  const model::Regressor* regressor_;  // the model's, alive as long as model_
  Vector theta0_;
};

/// The registry entry "slotine_li" (by default its model knows no payload).
inline ControllerType slotine_li_type() {
  return {"slotine_li", "Slotine–Li adaptive control with the plant's regressor (IJRR 1987)", true,
          PayloadKnowledge::Kind::none,
          [](ParameterReader& g, const ControllerContext& ctx) -> std::unique_ptr<const Controller> {
            const model::Regressor* regressor = ctx.model->regressor();
            if (!regressor) {
              throw ParameterError("type", "slotine_li needs the plant's dynamics as linear in its parameters (a "
                                           "regressor): two_link, three_link and urdf arms have one, " +
                                               ctx.model->type() + " has none yet");
            }
            return make_sized<SlotineLi>(SlotineLiGains(g, ctx.dofs, regressor->parameters()), ctx);
          },
          {{"Lambda", 5, 0.5, 50, true, true}, {"Kd", 20, 2, 2000, true, true}, {"gamma", 5, 0.05, 500, true, false}}};
}

}  // namespace elbench::control
