# Chapter 6 (docs/course/06-datum.md): a block of image observations only,
# for `alidade simulate` (keys: docs/simulation.md): 2 strips of 6 photos at
# 1:5000 in a local frame, no GPS, no IMU, no control; the camera known.
# Its datum is free: the course adjusts it under `datum free` and under
# minimum constraints (`fix`).
title = A block without datum
seed = 5
frame = local
flight = 765, 2, 6, 0
with_gps = off
with_imu = off
control_pattern = none
image_sigma_um = 4
