// The statically determinate support of the quasi-static load cases (METHOD.md §4): given in the
// body model, the modal supports, or, for a free body, chosen automatically.
#pragma once

#include <string>
#include <vector>

#include "fem/body_model.h"

namespace flexstress::fem {

/// [influence.supports] if given; else the modal [[supports]]; else (free-free modes) the first
/// interface node clamped (6 dofs); else, for a frame, the node nearest the centroid clamped (all
/// its dofs), for a solid a 3-2-1 support on three mesh nodes far apart. `description` receives
/// one line saying which.
/// @throws InputError if a free solid has no three mesh nodes off one line.
std::vector<Support> StaticCaseSupports(const BodyModel& m, std::string* description);

/// A 3-2-1 support on mesh nodes: a node A (3 translations), a node B far from it (the 2
/// components that best stop rotations about axes normal to AB), a node C far from the line AB
/// (the 1 that best stops the rotation about AB). Statically determinate for a 3D body.
std::vector<Support> ThreeTwoOneSupport(const BodyModel& m);

}  // namespace flexstress::fem
