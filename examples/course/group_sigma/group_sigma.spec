# A small block for the course's variance-component chapter (keys:
# docs/simulation.md): the block of ../blunder/blunder.spec, but with GPS
# noise of 15 cm. The project `simulated.adj` is this spec simulated, with
# its `sigma` record then changed to claim 5 cm for the GPS (README.md).
title = Course block with a wrong GPS sigma
seed = 12
frame = local
flight = 765, 3, 6, 0
image_sigma_um = 3
gps_sigma_m = 0.15
imu_sigma_deg = 0.003
control_sigma_m = 0.02
check_points = 4
estimate = mount.m1.lever mount.m1.boresight
