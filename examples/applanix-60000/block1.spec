# Block 1 of the ICC paper's production tests of an Applanix system
# (section 3.2, figure 3), for `alidade simulate` (keys: docs/simulation.md):
# 1:60000, 6 strips east-west and 3 north-south, a control grid. The camera
# is mounted turned by 180 degrees about its axis (boresight kappa near
# 180 deg, as the paper's Table 2); the IMU's heading drifts per strip: an
# offset of up to a minute and a rate of up to 0.05"/s, up to 2 arc-minutes
# at the ends of a 45-minute strip (the paper's figures 5 and 6). The
# project estimates c, x0, y0 and the boresight; the lever arm is known.
title = Applanix block 1, 1:60000
seed = 21
frame = utm
utm_zone = 31N
area_lat_deg = 41.7
area_lon_deg = 1.6

camera_c_mm = 153.02
camera_x0_mm = 0.005
camera_y0_mm = -0.008
given_c_mm = 153.0
given_x0_mm = 0
given_y0_mm = 0

flight = 9180, 6, 36, 3
velocity_m_s = 70
control_pattern = grid
control_spacing_m = 40000

image_sigma_um = 5
gps_sigma_m = 0.08
imu_sigma_deg = 0.005
control_sigma_m = 0.10

lever_given_m = 0, 0, 1.2
lever_m = 0, 0, 1.2
boresight_given_arcsec = 0, 0, 648000
boresight_arcsec = 265.57, -112.35, 648074.64

imu_drift_scope = strip
imu_offset_arcsec = 0,0,55; 0,0,-30; 0,0,20; 0,0,-60; 0,0,40; 0,0,-15; 0,0,35; 0,0,-45; 0,0,10
imu_rate_arcsec_s = 0,0,0.04; 0,0,-0.03; 0,0,0.05; 0,0,-0.02; 0,0,0.03; 0,0,-0.05; 0,0,0.01; 0,0,-0.04; 0,0,0.02

estimate = camera.cam.c camera.cam.x0 camera.cam.y0 mount.m1.boresight
