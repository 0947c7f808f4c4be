# The block of minimal-at.spec with tie points in every model (tie_pattern
# = grid): the full aerial triangulation the minimal one is compared with.
title = Full AT of the minimal-AT block, 1:20000
seed = 3
frame = utm
utm_zone = 31N
area_lat_deg = 41.6
area_lon_deg = 1.8

camera_c_mm = 153.02
camera_x0_mm = 0.005
camera_y0_mm = -0.008
given_c_mm = 153.0
given_x0_mm = 0
given_y0_mm = 0

flight = 3060, 6, 12, 0
velocity_m_s = 64
tie_pattern = grid

image_sigma_um = 4
gps_sigma_m = 0.05
imu_sigma_deg = 0.003
control_sigma_m = 0.05
check_points = 30

lever_given_m = 0.075, 0, 1.283
lever_m = 0.075, 0, 1.283
boresight_given_arcsec = 326, -32, 216
boresight_arcsec = 326, -32, 216

imu_drift_scope = strip
imu_offset_arcsec = 0,0,40; 0,0,-25; 0,0,60; 0,0,-35; 0,0,15; 0,0,-50
imu_rate_arcsec_s = 0,0,1.5; 0,0,-2.0; 0,0,0.8; 0,0,-1.2; 0,0,2.4; 0,0,-0.6
imu_drift_estimate = offset, rate
imu_drift_angles = heading

estimate = camera.cam.c camera.cam.x0 camera.cam.y0
