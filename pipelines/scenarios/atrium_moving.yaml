# The atrium of atrium_stationary.yaml, with the robot driving a 52 m loop through it at
# 0.6 m/s (the L-CAS robot was limited to 2.52 km/h = 0.7 m/s), 12 minutes at 10 Hz. Points
# stay in the sensor frame; each frame carries the true pose and the noisy odometry pose.
extends: atrium_stationary.yaml
name: atrium_moving
frames: 7200

robot:
  path: [[0, 0], [20, 0], [20, -6], [0, -6]]
  speed: 0.6
  repeat: loop
  odometry_noise:
    translation_per_m: 0.02    # m of error per sqrt(m) driven
    rotation_per_rad: 0.02     # rad per sqrt(rad) turned
    rotation_per_m: 0.005      # rad per sqrt(m) driven
