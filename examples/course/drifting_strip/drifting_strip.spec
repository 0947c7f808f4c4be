# A small block for the course's parameter-test chapter (keys:
# docs/simulation.md): the block of ../blunder/blunder.spec, whose IMU heading
# drifts by 4 arcsec/s in the second strip only. The project `simulated.adj`
# estimates no drift; `drift.adj` adds a heading drift rate per strip.
title = Course block with a drifting strip
seed = 12
frame = local
flight = 765, 3, 6, 0
image_sigma_um = 3
gps_sigma_m = 0.05
imu_sigma_deg = 0.003
control_sigma_m = 0.02
check_points = 4
estimate = mount.m1.lever mount.m1.boresight
imu_drift_scope = strip
imu_rate_arcsec_s = 0,0,0; 0,0,4; 0,0,0
