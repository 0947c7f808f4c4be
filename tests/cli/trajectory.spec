# A small block written as flight data: an SBET trajectory at 200 Hz with a
# 30 deg wander angle and an events file (docs/simulation.md, "Trajectories").
title = trajectory block
seed = 3
frame = utm
flight = 765, 2, 6, 0
lever_m = 0.05, -0.03, 1.25
sync_s = 0.002
estimate = mount.m1.lever mount.m1.boresight
trajectory_rate_hz = 200
trajectory_wander_deg = 30
