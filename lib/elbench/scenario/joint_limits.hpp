// A scenario against its arm's joint limits: the pose a scenario that names
// none starts from, and the poses it names checked, every joint at once.
#pragma once

#include <string>

#include "elbench/model/plant.hpp"
#include "elbench/scenario/scenario.hpp"
#include "elbench/scenario/yaml_node.hpp"

namespace elbench::scenario {

/// The description's home pose (an MJCF keyframe) where it gives one inside
/// its limits; else each joint at 0 where its range holds 0 (or it has
/// none), else at the middle of its range (at its one finite limit for a
/// half-open range): initial.q and reference.start when the scenario gives neither.
Vector default_pose(const model::Plant& plant);

/// One line naming the home pose default_pose took, or the joints it moved
/// off 0 and where to, or "" when it moved none (said once, as a note: the user did not choose it).
std::string default_pose_note(const model::Plant& plant);

/// Refuses, at the first offending entry, a pose of the reference or the
/// initial state outside the description's limits, naming every joint of
/// that pose that is outside with its range.
void check_position_limits(const YamlNode& top, const Scenario& s);

}  // namespace elbench::scenario
