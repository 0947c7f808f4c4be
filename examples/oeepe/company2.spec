# The OEEPE test's calibration block (ICC paper, section 4), data set of
# company 2, for `alidade simulate` (keys: docs/simulation.md): the block of
# company1.spec with the true boresight of Table 4 (6' 56.990", 3' 16.028",
# 179° 49' 21.521": the camera turned by 180 degrees), the lever arm 7.5 cm
# along the flight and 8.3 cm in height off its nominal value, and images
# of poorer quality (5.2 um of noise: residuals of 4.0 and 4.2 um in Table 5).
title = OEEPE calibration block, company 2
seed = 32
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

flight = 765, 3, 8, 2     # 1:5000: 3 strips of 8 photos, 2 cross strips
flight = 1530, 2, 5, 1    # 1:10000: 2 strips of 5 photos, 1 cross strip
velocity_m_s = 80, 88

image_sigma_um = 5.2
gps_sigma_m = 0.05
imu_sigma_deg = 0.003
control_sigma_m = 0.02
check_points = 6

lever_given_m = 0, 0, 1.2
lever_m = 0.075, 0, 1.283
boresight_arcsec = 416.990, 196.028, 647361.521

imu_drift_scope = strip
imu_rate_arcsec_s = 0,0,1.65; 0,0,-2.48; 0,0,1.03; 0,0,-1.24; 0,0,2.06; 0,0,-1.86; 0,0,1.44; 0,0,-1.03
imu_drift_estimate = rate
imu_drift_angles = heading

estimate = camera.cam.c camera.cam.x0 camera.cam.y0 mount.m1.lever mount.m1.boresight
boresight_given_arcsec = 0, 0, 648000
