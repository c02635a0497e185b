// One contract every controller of the factory must meet; a new controller
// is tested here for free.
#include <catch2/catch.hpp>

#include "elbench/control/factory.hpp"
#include "elbench/model/two_link_arm.hpp"
#include "test_support.hpp"

using namespace elbench::control;
using elbench::model::TwoLinkArm;
using elbench::test::V2;
using elbench::test::uniform2;

TEST_CASE("every controller: finite, deterministic, sized adaptive state", "[control][contract]") {
  const TwoLinkArm arm({}, 1.0);
  const ErrorBound<2> bound{V2(2.0, 3.2), V2(0.05, 0.05), V2(0.1, 0.1)};
  for (const auto& entry : kControllerTypes<TwoLinkArm>) {
    DYNAMIC_SECTION(entry.name) {
      const auto c = make_controller(entry.name, {}, arm);
      CHECK(c->type() == entry.name);
      REQUIRE(c->adaptive_size() >= 0);
      REQUIRE(c->adaptive_size() <= kMaxAdaptiveStates);
      const AdaptiveState z = c->z0();
      CHECK(z.size() == c->adaptive_size());
      CHECK(c->z0() == z);  // a fresh start is the same start
      std::mt19937 rng{42};
      for (int k = 0; k < 200; ++k) {
        ControlInput<2> in;
        in.t = std::uniform_real_distribution<double>(0, 150)(rng);
        in.bound = bound.at(in.t);
        in.ref.q = uniform2(rng, -M_PI, M_PI);
        in.ref.qd = uniform2(rng, -2, 2);
        in.ref.qdd = uniform2(rng, -5, 5);
        // A grid of errors strictly inside the bound: |e_i| ≤ 0.99 b_i.
        const V2 frac = uniform2(rng, -0.99, 0.99);
        in.x.q = in.ref.q + (frac.array() * in.bound.b.array()).matrix();
        in.x.qd = in.ref.qd + uniform2(rng, -3, 3);
        ControlOutput<2> a, b;
        REQUIRE(c->evaluate(in, z, a) == ControlStatus::ok);
        CHECK(a.tau.allFinite());
        CHECK(a.z_rate.size() == c->adaptive_size());
        CHECK(a.z_rate.allFinite());
        c->evaluate(in, z, b);
        CHECK(a.tau == b.tau);  // deterministic: bit for bit
        CHECK(a.z_rate == b.z_rate);
      }
    }
  }
}
