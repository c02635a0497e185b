// What elbench inspect shows of a chain whatever file described it (URDF
// or MJCF): its joints' table, and M(q), G(q) at a pose.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "elbench/model/chain_plant.hpp"

namespace elbench::cli {

/// One row per joint: its limits (deg, or m), effort, and the file's
/// per-joint columns (`columns`: a header and one value per joint each).
void print_joint_table(std::ostream& out, const model::ChainJoints& joints,
                       const std::vector<std::pair<std::string, Vector>>& columns);

/// M(q) and G(q) of the plant at --q-deg (or the arm's default pose), and a
/// note when that pose is outside the joints' limits.
void print_dynamics(std::ostream& out, const po::variables_map& vm, const model::Plant& plant,
                    const model::ChainJoints& joints);

/// --lock NAME=VALUE entries, as plant.locked_joints.
std::map<std::string, double> locked_joints(const po::variables_map& vm);

/// elbench inspect on an MJCF file (inspect_mjcf.cpp).
int inspect_mjcf(const po::variables_map& vm, const std::string& file);

}  // namespace elbench::cli
