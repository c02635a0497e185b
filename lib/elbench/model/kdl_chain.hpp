// KDL's chain (kdl_parser's reading of a URDF) as the kernel's description:
// the only place model/'s dynamics meet KDL's types.
#pragma once

#include <kdl/chain.hpp>
#include <kdl/rigidbodyinertia.hpp>

#include "elbench/model/chain_dynamics.hpp"

namespace elbench::model {

/// Each segment with a joint starts a body, each fixed segment joins the
/// body before it (or the base, where it neither moves nor counts but for
/// its potential energy). `unit_payload`: 1 kg of payload in the frame of
/// segment `payload_segment`.
ChainDescription describe_kdl_chain(const KDL::Chain& chain, std::size_t payload_segment,
                                    const KDL::RigidBodyInertia& unit_payload);

}  // namespace elbench::model
