# Chapter 6 of docs/course: the block of examples/course/blunder without any
# ground control (its datum comes from the GPS antenna positions alone) and
# with 8 check points to see how well that datum holds.
title = Course block without ground control
seed = 12
frame = local
flight = 765, 3, 6, 0
image_sigma_um = 3
gps_sigma_m = 0.05
imu_sigma_deg = 0.003
control_pattern = none
check_points = 8
estimate = mount.m1.lever mount.m1.boresight
