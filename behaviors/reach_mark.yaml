# reach_mark: find the red mark on the floor and put the nearest front paw on it (the reach
# mission, docs/background.md §10).
# Run by the state_machine behaviour plugin; the skills are plugins/skills/*; see docs/reach_mark.md.
schema_version: 1
description: stand, search with the head, locate the mark, shift the weight, put the nearest front paw on it
initial: initialise
states:
  - name: initialise
    skill: go_to_posture            # the reach stance, head at the first search tilt
    params:
      posture: reach_stance         # configs/robots/ers7.yaml: the stance search's widest reach zone (docs/reach_mark.md)
      head_rad: [-1.3, 0.0, -0.2]
      max_speed_rad_s: 2.0
      transition: planted           # the front paws stay put, the hind paws step (no foot dragged)
    timeout_s: 15
    transitions:
      - { on: succeeded, to: search }
      - { on: timeout, finish: timed_out }
  - name: search
    skill: head_sweep
    # nearest first: the marks the paws can reach lie at the lowest tilt (the reach zone). Every
    # plausible detection is a candidate; it stops at the first confirmed one a front paw reaches
    # (its reach check: margin_m, lift_m, press_m as locate's defaults), else chooses at the end
    params: { tilt_levels_rad: [-1.3, -0.75, -0.35], pan_max_rad: 0.9, nod_rad: -0.2, confirm_frames: 3 }
    timeout_s: 40
    transitions:
      - { on: succeeded, to: locate }
      - { on: not_found, finish: not_found }
      - { on: timeout, finish: not_found }
  - name: locate
    skill: locate_mark
    params:
      frames: 5
      margin_m: 0.015
      # no locate_poses_rad: with lookup tables, their poses (the mapper's fixed_head_poses)
      lift_m: 0.03                  # the reach path it checks; reach_paw executes it (blackboard reach.path)
      press_m: 0.002
      # only detections the floor check judged the whole mark are averaged (the configs' mark:
      # model): a part's centre is not the mark's
    timeout_s: 15
    max_visits: 3                   # a mark the sweep sees but locate keeps losing would loop search <-> locate
    after_max_visits: { finish: lost }   # to the episode's time limit; give up: seen, but could not be located
    transitions:
      - { on: succeeded, to: shift_weight }
      - { on: unreachable, finish: unreachable }
      - { on: lost, to: search }
      - { on: unsteady, to: search }    # something kept moving over the mark (max_unsteady_s): look again
      - { on: timeout, to: search }
  - name: shift_weight
    skill: shift_weight
    params: { margin_m: 0.015, max_speed_rad_s: 0.6 }
    timeout_s: 10
    transitions:
      - { on: succeeded, to: relocate }
      - { on: unbalanced, finish: unreachable }
      - { on: timeout, finish: timed_out }
  - name: relocate                  # re-detect from the shifted stance ("re-detect before lowering", docs/background.md §10)
    skill: locate_mark
    params:
      frames: 5
      margin_m: 0.015
      lift_m: 0.03
      press_m: 0.002
      keep_paw: true
    timeout_s: 8                    # max_unsteady_s (5 s) and the frames
    transitions:
      - { on: succeeded, to: reach }
      - { on: unreachable, to: reach }  # the new estimate is out of reach: keep the first location
      - { on: lost, to: reach }         # (reach_paw re-anchors it to the standing feet)
      - { on: unsteady, to: reach }
      - { on: timeout, to: reach }
  - name: reach
    skill: reach_paw
    params: { max_speed_rad_s: 0.8, hold_s: 0.5 }   # the path (lift_m, press_m): locate's or relocate's
    timeout_s: 15
    transitions:
      - { on: succeeded, finish: succeeded }
      - { on: missed, finish: missed }  # its own measurement cannot justify success (reason: the numbers)
      - { on: unreachable, finish: unreachable }
      - { on: timeout, finish: timed_out }
