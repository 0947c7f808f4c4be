# Guissona-like linear mapping block for `alidade simulate` (keys: docs/simulation.md):
# 40 photos at 1:5000 in 5 strips of 8, oriented by direct georeferencing
# only. The block is flown with the camera and the mount of the calibration
# block (examples/calibration): the same true principal distance, lever arm
# and boresight, the same nominal values written in the project, so that a
# calibration carried over from that block corrects them. The GPS/IMU is
# of the ICC's 1997 experiment: 10 cm kinematic GPS, 0.008 deg attitudes.
title = Guissona-like block, 1:5000
seed = 7
frame = utm
utm_zone = 31N
area_lat_deg = 41.78
area_lon_deg = 1.29

camera_c_mm = 153.02
camera_x0_mm = 0.005
camera_y0_mm = -0.008
given_c_mm = 153.0
given_x0_mm = 0
given_y0_mm = 0

flight = 765, 5, 8, 0     # 1:5000: 5 strips of 8 photos
velocity_m_s = 60

image_sigma_um = 5
gps_sigma_m = 0.10
imu_sigma_deg = 0.008
control_sigma_m = 0.02
control_pattern = none
check_points = 20

lever_given_m = 0, 0, 1.2
lever_m = 0.075, 0, 1.283
boresight_arcsec = 326, -32, 216
