driver: robotino_rest
url: http://127.0.0.1:80
max_speed: 0.3
rest: {sid: corridor_push, resend_hz: 20, connect_timeout: 0.5, read_timeout: 0.5, odometry_hz: 50, stop_zero_duration: 0.3, command_ttl: 0.2, backoff_initial: 0.1, backoff_max: 2.0}
safety: {max_angular_speed: 1.0, max_linear_accel: 0.5, max_angular_accel: 2.0, command_timeout: 0.3, state_timeout: 0.5, stop_on_bumper: true, bumper_latches: true}
