# A small block for the course's reliability chapter (keys: docs/simulation.md):
# one flight of 3 strips of 6 photos at 1:5000 in a local frame, GPS and IMU on
# every photo, four full control points. The project `simulated.adj` is this
# spec simulated, with one image coordinate then moved by 30 um (README.md).
title = Course block with a planted blunder
seed = 12
frame = local
flight = 765, 3, 6, 0
image_sigma_um = 3
gps_sigma_m = 0.05
imu_sigma_deg = 0.003
control_sigma_m = 0.02
check_points = 4
estimate = mount.m1.lever mount.m1.boresight
