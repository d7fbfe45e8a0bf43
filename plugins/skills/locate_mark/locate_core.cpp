// SPDX-License-Identifier: Apache-2.0
#include "pawprint/locate_mark/locate_core.hpp"

#include "pawprint/skills/reach_zone.hpp"

namespace pawprint::locate_mark {

HeadAngles look_at(const RobotModel& model, const Eigen::Vector3d& target_m,
                   const HeadAngles& start, double nod_rad) {
  return skills::look_at(model, target_m, start, nod_rad);
}

}  // namespace pawprint::locate_mark
