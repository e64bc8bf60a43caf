# Flight controller of Drone-Bee: TMAF thrust (or the DA-style baseline), Lee attitude, per-axis
# outer loop. Units SI, angles in degrees here only. Loaded by control::loadFlightControllerConfig.
thrust_law: tmaf            # tmaf | da_style

limits:
  max_tilt_deg: 35.0        # the DJI autopilot's roll/pitch limit
  thrust_min_percent: 0.0
  thrust_max_percent: 100.0
  max_accel_horizontal: 4.0 # m/s^2, norm of a*_xy from the outer loop
  max_accel_vertical: 3.0   # m/s^2
  max_yaw_rate_deg: 150.0   # the autopilot's yaw-rate limit

# TMAF: f(k) = f(k-1) + alpha e_a(k) + beta (e_a(k) - e_a(k-1)) / dt(k)
# Per-step contraction (beta = 0) needs alpha < 2 m / eta (m mass, eta N per %); for the
# 3.4 kg vehicle hovering near 50 % that bound is about 10, so 0.6 leaves a wide margin for the
# autopilot's and the rotors' lag and for heavier payloads.
tmaf:
  alpha: 0.6
  beta: 0.005
  # Horizontal force goes through the autopilot's attitude loop (~0.2 s lag, slower still with
  # an apple 0.84 m ahead), far slower than thrust acts on z. The loop then needs phase lead:
  # summed over steps the beta term is a proportional feedback of e_a with gain beta/dt, so the
  # law is PI on the acceleration error with its zero at alpha/beta = 7 rad/s, just above the
  # attitude loop's ~5 rad/s. Without it (beta_h 0) the loop rings with the apple held and
  # diverged after the stem let go (pitch to the 35 deg limit); see docs/control/README.md for
  # the sweep (alpha_h 0.2-0.5 x beta_h 0.035-0.07 all hold the grasp). 0.25 / 0.035 (the zero
  # kept at 7 rad/s, the gain 0.7 x the 0.35 / 0.05 of session 2): the stiffer pair rang at
  # ~1.5 Hz at the end of a line with an apple held (Deliver up to 8 s; docs/mission "Session 4").
  alpha_horizontal: 0.25
  beta_horizontal: 0.035
  ground_headroom_percent: 30.0

# DA-style baseline: F = m_hat (a_r - g) + K_a integral(a_r - a). Its model: the nominal vehicle
# as flown without payload (3.4 kg, airframe 2.5 kg + gripper 0.9 kg) and the thrust per percent
# at full battery (the experiments calibrate it once in hover). A grasped apple and battery sag
# are what the model does not know. K_a is tuned for this vehicle as TMAF's gains are: 20 kg/s
# (integral rate K_a/m ~ 6 /s) gave the lowest hover RMSE and 15 N peak that still holds the
# grasp; 40 rings with the apple, 80 is unstable; the old 2 kg/s was too weak to pull an apple
# off its stem (docs/control/README.md has the sweep).
da_style:
  mass_estimate: 3.4
  newtons_per_percent: 0.667
  k_a: 20.0

# goTo() (Hover, Retreat, Deliver, ReturnToHover) flies a straight line at rest-to-rest with
# these limits instead of stepping the position setpoint (control/straight_line_trajectory.hpp);
# the outer loop then tracks position with the line's velocity and acceleration fed forward.
# 2.5 m/s^2 is 14 deg of tilt, well inside the 35 deg limit and the 4 m/s^2 outer-loop clip, so
# the loop keeps authority to correct while it follows. Speeds 0 turn it off.
trajectory:
  max_speed_horizontal: 1.5
  max_speed_vertical: 0.7
  max_accel_horizontal: 2.5
  max_accel_vertical: 1.5
  acceleration_lead: 0.15   # s: a* asked this early (TMAF integrates, then the autopilot tilts)
  retarget_distance: 0.10   # m: a goTo() this near the running line's goal shifts its end smoothly (0 = always re-plan)

outer_loop:
  # max_velocity clips v_ff + kp e: above the trajectory's 1.5 m/s so that a line is followed
  # with room to correct
  horizontal: {kp: 1.2, kv: 2.5, max_velocity: 2.0, bumpless_tau: 0.5}
  vertical:   {kp: 1.5, kv: 3.0, max_velocity: 0.8, bumpless_tau: 0.5}

hover_thrust_percent: 50.0  # TMAF's initial state; a guess is enough, TMAF finds the rest
idle_thrust_percent: 5.0
accel_filter_hz: 15.0       # low-pass on the EKF's acceleration (rotor vibration), 0 = off
takeoff_speed: 0.5
landing_speed: 0.3
ground_height: 0.05
touchdown_time: 0.5
touchdown_stall_time: 1.5     # a stalled descent this long near the take-off height is the ground too
touchdown_stall_speed: 0.05   # m/s   (the height test alone trusts an altitude that drifts)
touchdown_stall_height: 0.30  # m
nominal_period: 0.01        # 100 Hz
monitor_window: 10.0
max_state_age: 0.2
