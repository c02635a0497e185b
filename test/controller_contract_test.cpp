// One contract every registered controller must meet, on plants of 2, 3 and
// 4 joints (the fixed-size laws and the Eigen::Dynamic one); a new
// controller is tested here for free. Then the Eigen::Dynamic instantiation
// of each law against the fixed-size one the registry builds.
#include <catch2/catch.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "elbench/control/ablf.hpp"
#include "elbench/control/asmc.hpp"
#include "elbench/control/blf_model.hpp"
#include "elbench/control/cbf.hpp"
#include "elbench/control/computed_torque.hpp"
#include "elbench/control/controller_types.hpp"
#include "elbench/control/error_bound.hpp"
#include "elbench/control/funnel.hpp"
#include "elbench/control/pd_gravity.hpp"
#include "elbench/control/ppc.hpp"
#include "elbench/control/proposed.hpp"
#include "elbench/model/three_link_arm.hpp"
#include "elbench/model/two_link_arm.hpp"
#include "planar_chain_plant.hpp"
#include "test_support.hpp"

using namespace elbench::control;
using elbench::ParameterReader;
using elbench::ParameterValues;
using elbench::Vector;
using elbench::model::Plant;
using elbench::test::ControlData;
using elbench::test::ControlResult;
using elbench::test::numbers;
using elbench::test::uniform;

namespace {

struct PlantCase {
  std::string name;
  std::shared_ptr<const Plant> plant;
};

/// 2 and 3 joints run the fixed-size laws, 4 the Eigen::Dynamic ones.
std::vector<PlantCase> plants() {
  return {
      {"two_link", std::make_shared<elbench::model::TwoLinkArm>()},
      {"three_link", std::make_shared<elbench::model::ThreeLinkArm>()},
      {"planar_chain n=4", std::make_shared<elbench::test::PlanarChain>(
                               std::vector<double>{1.2, 0.9, 0.6, 0.3}, std::vector<double>{0.9, 0.7, 0.5, 0.3},
                               std::vector<double>{0.4, 0.35, 0.2, 0.15}, 0.04, 9.81,
                               std::vector<double>{0.1, 0.08, 0.05, 0.03})},
  };
}

/// A payload on [10, 60) s, so seeded times in [0, 150] s see it both ways.
const std::vector<elbench::model::PayloadEvent> kSchedule{{10.0, 60.0, 1.0}};

/// Whether law `type` can be built on `plant` at all: slotine_li needs the
/// plant's regressor, which the test-only planar chain does not have.
bool builds_on(const ControllerType& type, const Plant& plant) {
  return type.name != "slotine_li" || plant.regressor() != nullptr;
}

/// What a scenario gives a type that says nothing: its default knowledge.
PayloadKnowledge default_knowledge(const ControllerType& type) {
  return type.default_payload == PayloadKnowledge::Kind::exact ? PayloadKnowledge::exact(kSchedule)
                                                                : PayloadKnowledge::none();
}

/// The context a scenario builds: a model only for model-based types, and
/// actuators' limits (the plant's effort, else 1e4 N·m, a box these
/// inputs do not reach, so a law that plans within it is its filter).
ControllerContext context_for(const ControllerType& type, const std::shared_ptr<const Plant>& plant) {
  ControllerContext ctx;
  ctx.dofs = plant->dofs();
  ctx.torque_limit = plant->effort_limits() ? plant->effort_limits() : Vector::Constant(ctx.dofs, 1e4);
  // A task-space box these inputs do not reach (1 km), for a law that keeps one (task_cbf).
  ctx.task_bound = ErrorBound{Vector::Constant(3, 1e3), Vector::Constant(3, 1e3), Vector::Zero(3)};
  if (type.uses_model) {
    ctx.model = plant;
    ctx.payload = default_knowledge(type);
  }
  return ctx;
}

/// A seeded input: references anywhere, errors strictly inside the bound
/// (|e_i| ≤ 0.99 b_i), b from paper eq. 2.
ControlData sample_input(std::mt19937& rng, const ErrorBound& bound, int n) {
  ControlData in;
  in.t = std::uniform_real_distribution<double>(0, 150)(rng);
  in.b.resize(n);
  in.bd.resize(n);
  in.bdd.resize(n);
  bound.at(in.t, in.b, in.bd, in.bdd);
  in.q_ref = uniform(rng, n, -M_PI, M_PI);
  in.qd_ref = uniform(rng, n, -2, 2);
  in.qdd_ref = uniform(rng, n, -5, 5);
  const Vector frac = uniform(rng, n, -0.99, 0.99);
  in.q = in.q_ref + (frac.array() * in.b.array()).matrix();
  in.qd = in.qd_ref + uniform(rng, n, -3, 3);
  return in;
}

/// The same input with e and ė halved: nearer the reference, where every
/// funnel holds.
ControlData toward_reference(ControlData in) {
  in.q = in.q_ref + 0.5 * (in.q - in.q_ref);
  in.qd = in.qd_ref + 0.5 * (in.qd - in.qd_ref);
  return in;
}

ErrorBound bound_for(int n) {
  return {Vector::LinSpaced(n, 2.0, 3.2), Vector::Constant(n, 0.05), Vector::Constant(n, 0.1)};
}

}  // namespace

TEST_CASE("every controller: finite, deterministic, sized, on every joint count", "[control][contract]") {
  for (const PlantCase& pc : plants()) {
    const int n = pc.plant->dofs();
    const ErrorBound bound = bound_for(n);
    for (const ControllerType& entry : controller_types().entries()) {
      DYNAMIC_SECTION(entry.name << " on " << pc.name) {
        if (!builds_on(entry, *pc.plant)) {
          // Its refusal is the contract here: named, at build time, never at a run.
          CHECK_THROWS_WITH(make_controller(entry.name, {}, context_for(entry, pc.plant)),
                            Catch::Contains("has none yet"));
          continue;
        }
        const auto c = make_controller(entry.name, {}, context_for(entry, pc.plant));
        CHECK(c->type() == entry.name);
        CHECK(c->dofs() == n);
        REQUIRE(c->adaptive_size() >= 0);
        const Vector z = c->z0();
        CHECK(z.size() == c->adaptive_size());
        std::mt19937 rng{42};
        ControlData previous = sample_input(rng, bound, n);
        for (int k = 0; k < 200; ++k) {
          ControlData in = sample_input(rng, bound, n);
          // evaluate() sizes τ as dofs() and ż as adaptive_size(), starts
          // them as NaN and guards the entry past each end.
          ControlResult a = elbench::test::evaluate(*c, in, z);
          // Inside the position bound, only a law's own second funnel (on a
          // velocity) may refuse the input, and it must do so every time;
          // the state is then moved halfway to the reference until it is in.
          for (int shrink = 0; a.status != ControlStatus::ok && shrink < 30; ++shrink) {
            CHECK(a.status != ControlStatus::outside_position_bound);
            CHECK(elbench::test::evaluate(*c, in, z).status == a.status);
            in = toward_reference(in);
            a = elbench::test::evaluate(*c, in, z);
          }
          REQUIRE(a.status == ControlStatus::ok);
          CHECK_FALSE(a.wrote_past_end);
          CHECK(a.tau.allFinite());  // also: every entry was written
          CHECK(a.z_rate.allFinite());
          // No state hidden between calls: another input in between, then
          // the same input gives the same result, bit for bit.
          (void)elbench::test::evaluate(*c, previous, z);
          const ControlResult b = elbench::test::evaluate(*c, in, z);
          CHECK(a.tau == b.tau);
          CHECK(a.z_rate == b.z_rate);
          previous = in;
        }
        CHECK(c->z0() == z);  // evaluating did not move the law's start
      }
    }
  }
}

namespace {

/// How to build one law directly as Law<Eigen::Dynamic>, and per-joint
/// gains that differ between joints (a joint mix-up would show).
struct DynamicLaw {
  std::string type;
  std::function<ParameterValues(int n)> gains;
  std::function<std::unique_ptr<const Controller>(ParameterReader&, const ControllerContext&)> make_dynamic;
};

ParameterValues per_joint(const std::string& a, const std::string& b, int n, double a0, double b0) {
  ParameterValues g;
  for (int i = 0; i < n; ++i) {
    g[a].numbers.push_back(a0 + 0.3 * i);
    g[b].numbers.push_back(b0 - 0.5 * i);
  }
  return g;
}

template <template <int> class Law, class Gains>
std::unique_ptr<const Controller> dynamic(ParameterReader& r, const ControllerContext& ctx) {
  return std::make_unique<Law<Eigen::Dynamic>>(Gains(r, ctx.dofs), ctx);
}

std::vector<DynamicLaw> dynamic_laws() {
  return {
      {"proposed",
       [](int n) {
         ParameterValues g = per_joint("Phi", "Lambda", n, 1.1, 4.5);
         g["eta"] = numbers({0.1, 0.2, 0.3, 0.4, 0.5});
         return g;
       },
       dynamic<Proposed, ProposedGains>},
      {"ablf", [](int n) { return per_joint("k1", "k2", n, 1.1, 4.5); }, dynamic<Ablf, AblfGains>},
      {"asmc", [](int n) { return per_joint("lambda", "K", n, 1.1, 4.5); }, dynamic<Asmc, AsmcGains>},
      {"pd_gravity", [](int n) { return per_joint("Kp", "Kd", n, 90.0, 21.0); }, dynamic<PdGravity, PdGains>},
      {"computed_torque", [](int n) { return per_joint("Kp", "Kd", n, 90.0, 21.0); },
       dynamic<ComputedTorque, PdGains>},
      {"ppc", [](int n) { return per_joint("k1", "rho_v0", n, 1.1, 20.0); }, dynamic<Ppc, PpcGains>},
      {"funnel", [](int n) { return per_joint("gain", "psi0", n, 1.1, 100.0); }, dynamic<Funnel, FunnelGains>},
      {"blf_model", [](int n) { return per_joint("kappa", "K2", n, 1.1, 20.0); }, dynamic<BlfModel, BlfModelGains>},
      {"cbf", [](int n) { return per_joint("Kp", "Kd", n, 90.0, 21.0); }, dynamic<Cbf, CbfGains>},
  };
}

}  // namespace

TEST_CASE("Law<Eigen::Dynamic> gives the fixed-size law's torque", "[control][contract]") {
  // For n = 2 and 3 the registry builds Law<2> and Law<3>. Both
  // instantiations run the same coefficient-wise expressions on the same
  // numbers (the model-based laws call the same plant); only a reduction
  // (squaredNorm, norm) could add in another order, Eigen unrolling it for
  // fixed sizes and looping for dynamic ones. With n = 2 a reduction is one
  // addition, and IEEE addition commutes. With n = 3 Eigen 3.4 sums
  // predux(x0, x1) + x2 on both paths whenever a packet holds two doubles
  // (SSE2, NEON; Redux.h: the fixed unroller takes one packet and the tail,
  // the dynamic loop one aligned packet and the tail; with AVX the dynamic
  // loop falls back to ((x0 + x1) + x2), the same order). So: bit for bit.
  // Only a build without vectorisation (EIGEN_DONT_VECTORIZE: the fixed
  // unroller then sums x0 + (x1 + x2)) or with FMA contraction (-mfma) could
  // differ, by an ulp per reduction; compare to 1e-15 relative there.
  const std::vector<PlantCase> cases = plants();
  for (const DynamicLaw& law : dynamic_laws()) {
    for (int which = 0; which < 2; ++which) {  // two_link, three_link
      const PlantCase& pc = cases[static_cast<std::size_t>(which)];
      const int n = pc.plant->dofs();
      DYNAMIC_SECTION(law.type << " on " << pc.name) {
        const ControllerType* type = controller_types().find(law.type);
        REQUIRE(type);
        ControllerContext ctx = context_for(*type, pc.plant);
        const auto fixed = make_controller(law.type, law.gains(n), ctx);
        ParameterReader reader(law.gains(n));
        const auto dyn = law.make_dynamic(reader, ctx);
        reader.reject_unused();
        REQUIRE(dyn->adaptive_size() == fixed->adaptive_size());
        CHECK(dyn->z0() == fixed->z0());
        std::mt19937 rng{42};
        std::uniform_real_distribution<double> gain(0.0, 5.0);
        const ErrorBound bound = bound_for(n);
        for (int k = 0; k < 200; ++k) {
          ControlData in = sample_input(rng, bound, n);
          Vector z = fixed->z0();
          for (Eigen::Index j = 0; j < z.size(); ++j) z[j] = gain(rng);  // adaptive gains K̂ ≥ 0
          ControlResult a = elbench::test::evaluate(*fixed, in, z);
          ControlResult b = elbench::test::evaluate(*dyn, in, z);
          for (int shrink = 0; a.status != ControlStatus::ok && shrink < 30; ++shrink) {  // a second funnel refused
            REQUIRE(a.status == b.status);
            in = toward_reference(in);
            a = elbench::test::evaluate(*fixed, in, z);
            b = elbench::test::evaluate(*dyn, in, z);
          }
          REQUIRE(a.status == ControlStatus::ok);
          REQUIRE(b.status == ControlStatus::ok);
          CHECK(a.tau == b.tau);
          CHECK(a.z_rate == b.z_rate);
        }
      }
    }
  }
}

TEST_CASE("past kMaxJoints a law is refused, and so is a plant", "[control][contract]") {
  // The stack scratch of LocalVec<Eigen::Dynamic> holds 32 joints; 33 must
  // be a message, not an overflow.
  ControllerContext ctx;
  ctx.dofs = elbench::kMaxJoints + 1;
  try {
    make_controller("proposed", {}, ctx);
    FAIL("built a law for 33 joints");
  } catch (const elbench::ParameterError& e) {
    CHECK(e.key() == "type");
    CHECK_THAT(e.what(), Catch::Matchers::Contains("at most 32 joints, this plant has 33"));
  }
  struct Wide final : Plant {
    Wide() : Plant(std::vector<std::string>(elbench::kMaxJoints + 1, "j")) {}
    std::string type() const override { return "wide"; }
    void mass_matrix(elbench::ConstVecRef, double, elbench::MatRef) const override {}
    void coriolis_matrix(elbench::ConstVecRef, elbench::ConstVecRef, double, elbench::MatRef) const override {}
    void gravity(elbench::ConstVecRef, double, elbench::VecRef) const override {}
    void friction(elbench::ConstVecRef, elbench::VecRef) const override {}
    double potential_energy(elbench::ConstVecRef, double) const override { return 0.0; }
  };
  CHECK_THROWS_WITH(Wide(), Catch::Matchers::Contains("a plant has at most 32 joints, this one 33"));
}

TEST_CASE("every law's tunable gains are keys it reads, over a range it accepts", "[control][contract][tune]") {
  const auto cases = plants();
  const PlantCase& pc = cases.front();
  const int n = pc.plant->dofs();
  std::mt19937 rng{7};
  // A quarter of the way to the bound: inside every law's domain (funnels too).
  const ControlData in = toward_reference(toward_reference(sample_input(rng, bound_for(n), n)));
  for (const ControllerType& entry : controller_types().entries()) {
    DYNAMIC_SECTION(entry.name) {
      REQUIRE(!entry.tunable.empty());  // every law of the library is tuned with the same budget
      CHECK_NOTHROW(check_tunable(entry.name, entry.tunable));  // what a plugin's declaration is held to
      for (const TunableGain& gain : entry.tunable) {
        CAPTURE(gain.key);
        CHECK(gain.low < gain.high);
        if (gain.log) CHECK(gain.low > 0.0);
        const auto at = [&](double v) {
          elbench::ParameterValue value;
          value.numbers.assign(gain.per_joint ? static_cast<std::size_t>(n) : 1u, v);
          const auto c = make_controller(entry.name, {{gain.key, value}}, context_for(entry, pc.plant));
          const ControlResult r = elbench::test::evaluate(*c, in, c->z0());
          Vector out(r.tau.size() + r.z_rate.size());
          out << r.tau, r.z_rate;  // an adaptation rate moves ż, not τ
          return out;
        };
        // Both ends build (a key the law does not read would be refused),
        // and the gain moves τ or ż: it is not read and ignored.
        CHECK(at(gain.low) != at(gain.high));
        // The declared default is the law's own: setting it changes nothing.
        CHECK(gain.low <= gain.default_value);
        CHECK(gain.default_value <= gain.high);
        const auto c = make_controller(entry.name, {}, context_for(entry, pc.plant));
        const ControlResult unset = elbench::test::evaluate(*c, in, c->z0());
        REQUIRE(unset.tau.allFinite());  // else the comparisons above prove nothing
        Vector as_default(unset.tau.size() + unset.z_rate.size());
        as_default << unset.tau, unset.z_rate;
        CHECK(at(gain.default_value) == as_default);
      }
    }
  }
}
