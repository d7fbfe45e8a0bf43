# Where `pawprint eval` places marks and distractors for behaviors/reach_mark.yaml (world frame:
# robot at the origin facing +x, metres; |y| bands are used on both sides); docs/evaluation.md.
schema_version: 1
# Reachable marks: uniform over the usable cells (reachable by a front paw with the whole reach
# path, and seen whole) of the reach zone of posture reach_stance (configs/robots/ers7.yaml, the
# stance behaviors/reach_mark.yaml goes to), computed once per config at the start of the eval
# with that config's reach instances (plugins/skills/support/include/pawprint/skills/reach_zone.hpp).
# The mark size is the world's mark unless mark_size_m is given.
reachable: {zone: {posture: reach_stance, cell_mm: 2.5}}
# Just outside the zone: within 3 cm of a usable cell, in no paw's zone (the right outcome there
# is `unreachable`).
near_miss: {share: 0.15, within_m: 0.03}
# Far out of reach (share: --unreachable-share); the right outcome is `unreachable`.
out_of_reach: {x_m: [0.28, 0.36], abs_y_m: [0.0, 0.08]}
mark_yaw_deg: [0, 90]
# --world-variations distractors: 1 to 3 objects in this band, clearance_m away from the mark's
# edge and from every paw.
distractors: {x_m: [0.12, 0.40], abs_y_m: [0.0, 0.20], clearance_m: 0.02}
