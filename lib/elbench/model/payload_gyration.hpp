// A payload's radii of gyration as a chain plant's scenario gives them
// (`plant.payload_gyration`, URDF and MJCF alike): three lengths whose
// squares are the principal moments per kilogram of a real body.
#pragma once

#include <Eigen/Core>
#include <string>

#include "elbench/model/parameters.hpp"
#include "elbench/model/physical_range.hpp"

namespace elbench::model {

/// Reads `payload_gyration` (m, [0, 0, 0] by default: a point mass). Throws
/// ParameterError for a radius outside its range, or radii no body has:
/// the principal moments k_x², k_y², k_z² must each be at most the sum of
/// the other two (the triangle inequality).
inline Eigen::Vector3d read_payload_gyration(ParameterReader& r) {
  const auto k = r.list("payload_gyration", {0.0, 0.0, 0.0}, Rule::nonnegative);
  for (int a = 0; a < 3; ++a) require_physical(k[a], "payload_gyration." + std::to_string(a), kGyrationRadius);
  const Eigen::Vector3d radii(k[0], k[1], k[2]);
  const Eigen::Vector3d moments = radii.cwiseProduct(radii);
  if (2 * moments.maxCoeff() > moments.sum() * (1 + 1e-12)) {
    throw ParameterError("payload_gyration",
                         "no body has these radii: the largest squared radius must be at most the sum of the other "
                         "two (the triangle inequality of its principal moments), got " +
                             describe(k[0]) + ", " + describe(k[1]) + ", " + describe(k[2]) + " m");
  }
  return radii;
}

}  // namespace elbench::model
