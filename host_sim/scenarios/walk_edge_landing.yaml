# THOR's gait (walk.yaml) with the landing soles' edge contacts
# (control/behaviour/edge_contact.hpp; controller.yaml edge_contact:, off by
# default): the soles land 0.02 rad toe down and touch toe first, so the heel
# strike is taken at 40 N (the toe's own load; 150 N came only with the heel
# slapping down 30-60 ms later), the landing sole is a line contact at its
# toe until the heel is down, and the replan at the heel strike bridges the
# VRP (0.1 s) instead of stepping it. CoP tracking (Feng Fig. 4) max / rms:
# these 4 steps 50.0 / 5.9 mm, `walk`'s 10 steps 49.9 / 6.3 mm against the
# default's 94.6 / 8.3 mm
# (docs/balance-walking.md, "Landing on an edge (session 10)").
name: walk_edge_landing
description: "walk 4 steps of 0.175 m at 3.5 s per step, landing soles on their toe edge as line contacts"
duration: 20
seed: 1
terrain: {type: flat}
walk: {type: straight, steps: 4, step_length: 0.175, step_duration: 3.5, transfer_fraction: 0.2, apex: 0.09, start: 1.0,
       heel_strike_force: 40, late_heel_strike_force: 40, replan_vrp_bridge: 0.1, edge_contact: true}
# The joints held between physics steps (the simulator's model before session
# 12): its swinging soles reach the ground 0.02 rad toe-down, so every landing
# is on the toe edge, which is what this scenario exercises. With the joints
# moving on (robot.yaml's default) the soles land flat and the edge contacts
# never engage (0 pivots; docs/simulator.md, "Joints between physics steps").
sim: {joint_motion: hold}
