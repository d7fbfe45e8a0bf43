# Where `pawprint eval` places marks and distractors for behaviors/reach_mark.yaml (world frame:
# robot at the origin facing +x, metres; |y| bands are used on both sides). The reachable band is
# the one the crouched stance both sees and reaches; marks out_of_reach must end `unreachable`.
# Read by plugins/backends/mujoco_sim/evaluation.cpp (docs/evaluation.md).
schema_version: 1
# Measured (docs/reach_mark.md): nearer than x 0.100 the paw hides the mark; beyond 0.106 the
# reach after the balance shift runs out (200 episodes with lookup_table, which locates without
# calibration's bias: every mark at x >= 0.1068 ended `unreachable`); nearer the paw line than
# |y| 0.042 the hover path leaves the elevator's limit.
reachable: {x_m: [0.100, 0.106], abs_y_m: [0.042, 0.055]}
out_of_reach: {x_m: [0.28, 0.36], abs_y_m: [0.0, 0.08]}
mark_yaw_deg: [0, 90]
# --world-variations distractors: 1 to 3 objects in this band, clearance_m away from the mark's
# edge and from every paw.
distractors: {x_m: [0.12, 0.40], abs_y_m: [0.0, 0.20], clearance_m: 0.02}
