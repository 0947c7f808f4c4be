# Aerial ISO block of the benchmarks (bench/run_aerial.sh, bench/README.md
# "Aerial blocks"; keys: docs/simulation.md). The size is not given here:
# run_aerial.sh appends one `flight = 765, STRIPS, PHOTOS_PER_STRIP, 2` line
# (1:5000 with the 153 mm camera, two cross strips) per block of the series.
# GPS and IMU on every photo, a GPS shift and an IMU heading drift rate per
# strip, the lever arm and the boresight estimated, full control points on a
# 5 km grid, tie points on a 55 m ground grid (about 390 image points per
# photo, so the number of observations grows with the number of photos).
title = aerial ISO benchmark block
seed = 1
frame = utm
utm_zone = 31N
area_lat_deg = 41.5
area_lon_deg = 2.0

velocity_m_s = 60, 66
tie_spacing_m = 55
control_pattern = grid
control_spacing_m = 5000

image_sigma_um = 4
gps_sigma_m = 0.05
imu_sigma_deg = 0.003
control_sigma_m = 0.02

lever_given_m = 0, 0, 1.2
lever_m = 0.075, 0, 1.283
boresight_arcsec = 326, -32, 216

gps_drift_scope = strip
gps_shift_m = 0.05,-0.03,0.08; -0.04,0.06,-0.05; 0.02,0.01,0.10; -0.06,-0.02,0.03
gps_drift_estimate = shift
imu_drift_scope = strip
imu_rate_arcsec_s = 0,0,0.02; 0,0,-0.03; 0,0,0.01; 0,0,-0.015
imu_drift_estimate = rate
imu_drift_angles = heading

estimate = mount.m1.lever mount.m1.boresight
