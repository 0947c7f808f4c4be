# The OEEPE test's calibration block (ICC paper, section 4), data set of
# company 1, for `alidade simulate` (keys: docs/simulation.md): 1:5000 (3
# strips of 8, 2 cross strips) and 1:10000 (2 strips of 5, 1 cross strip),
# nearly constant speed (80 and 88 m/s), four control points. True boresight
# of Table 4 (5' 26.101", -31.896", 3' 36.160"), the lever arm 6.5 cm along
# the flight and 10.0 cm in height off its nominal value (section 4.2),
# image noise of 4.5 um, which leaves image residuals of the RMS of Table 5
# (3.6 and 3.7 um), a heading drift per strip.
title = OEEPE calibration block, company 1
seed = 31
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

image_sigma_um = 4.5
gps_sigma_m = 0.05
imu_sigma_deg = 0.003
control_sigma_m = 0.02
check_points = 6

lever_given_m = 0, 0, 1.2
lever_m = 0.065, 0, 1.300
boresight_arcsec = 326.101, -31.896, 216.160

imu_drift_scope = strip
imu_rate_arcsec_s = 0,0,1.65; 0,0,-2.48; 0,0,1.03; 0,0,-1.24; 0,0,2.06; 0,0,-1.86; 0,0,1.44; 0,0,-1.03
imu_drift_estimate = rate
imu_drift_angles = heading

estimate = camera.cam.c camera.cam.x0 camera.cam.y0 mount.m1.lever mount.m1.boresight
