# Chapter 7 of docs/course: the two-height block of two_heights.spec without
# its cross strips.
title = Calibration flight without cross strips
seed = 1
frame = utm
utm_zone = 31N
area_lat_deg = 41.5
area_lon_deg = 2.0
camera_c_mm = 153.02
camera_x0_mm = 0.005
camera_y0_mm = -0.008
given_c_mm = 153.0
given_x0_mm = 0
given_y0_mm = 0
image_sigma_um = 3.6
gps_sigma_m = 0.05
imu_sigma_deg = 0.003
control_sigma_m = 0.02
lever_given_m = 0, 0, 1.2
lever_m = 0.075, 0, 1.283
boresight_arcsec = 326, -32, 216
flight = 765, 3, 8, 0
flight = 1530, 2, 5, 0
velocity_m_s = 60, 66
estimate = camera.cam.c camera.cam.x0 camera.cam.y0 mount.m1.lever mount.m1.boresight
