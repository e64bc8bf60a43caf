# Drone-Bee vehicle model (Kumar & Behera, RA-L 2024, "Design, Localization, Perception, and Control
# for GPS-Denied Autonomous Aerial Grasping and Harvesting"; "paper" below).
# Frames: body FLU with the origin at the rotor centroid, in the rotor plane. SI units.
# Every value says where it comes from: [paper], [datasheet ...], [derived: how], or [assumption].

airframe:                       # frame, motors, props, battery, companion computer, cameras
  mass: 2.5                     # kg [paper: 2.5 kg without the gripper]
  # [assumption] The paper balances the off-centre arm; we put the airframe CoM (battery aft and
  # low) where the empty vehicle's composite CoM falls on the rotor centroid in x:
  # -0.9 kg * 0.40 m / 2.5 kg = -0.144 m.
  com: [-0.144, 0.0, -0.08]     # m, body
  inertia: [0.070, 0.070, 0.120]  # kg m^2, diagonal about its CoM [assumption: 4 x 0.2 kg motor+prop
                                  # at 0.37 m plus a 1.5 kg central box; order of DJI M600-class frames]

gripper:                        # carbon arm, Actuonix P16 actuator, three-finger jaw
  mass: 0.9                     # kg [paper: 3.4 kg with gripper - 2.5 kg]
  com: [0.40, 0.0, -0.05]       # m, body [assumption: arm tube spread over 0.84 m, jaw + actuator at the tip]
  inertia: [0.002, 0.050, 0.050]  # kg m^2 about its CoM [derived: thin rod m L^2/12, L = 0.84 m]

rotors:
  # X configuration, front-right and back-left CCW (PX4 quad-X order). Hubs at +-0.26 m: a 0.90 m
  # square footprint [paper: 0.90 x 0.90 x 0.45 m] minus one 15-inch prop diameter (0.381 m).
  positions:
    - [0.26, -0.26, 0.0]        # 0 front-right
    - [-0.26, 0.26, 0.0]        # 1 back-left
    - [0.26, 0.26, 0.0]         # 2 front-left
    - [-0.26, -0.26, 0.0]       # 3 back-right
  spin: [1, 1, -1, -1]          # +1 = CCW seen from above
  # [derived] "Able to carry 1.2 kg at 70 % motor spin" [paper]: (3.4 + 1.2) kg * g = 45.1 N at
  # 0.7 max speed -> 92.1 N total, 23.0 N per rotor at max speed; k_T = 23.0 / 750^2.
  thrust_coeff: 4.092e-5        # N/(rad/s)^2
  torque_coeff: 6.55e-7         # N m/(rad/s)^2 [assumption: Q/T = 0.016 m, typical of 15-inch props]
  max_speed: 750.0              # rad/s at full duty, reference voltage [assumption: ~7200 rpm, ~340 KV on 6S]
  idle_speed: 90.0              # rad/s armed at zero thrust [assumption: 12 % like DJI idle]
  tau_up: 0.035                 # s [assumption: large props, ESC without active braking]
  tau_down: 0.060               # s [assumption: spin-down is slower, only aerodynamic drag brakes]
  rotor_drag_coeff: 2.2e-4      # N s/m per rad/s [assumption: ~0.4 kg/s total at hover, cf. Faessler 2018]
  reference_voltage: 22.2       # V [paper: 6S at 22 V; nominal 3.7 V/cell], where max_speed holds

battery:                        # 6S LiPo
  cells: 6                      # [paper]
  capacity_ah: 8.0              # [assumption: 6S 8000 mAh class for a 3.4 kg vehicle]
  internal_resistance: 0.025    # ohm [assumption: 6 x 3 mOhm cells + wiring, connector]
  initial_soc: 1.0              # 0..1 (set 0.5 for the paper's 50 % battery case)
  powertrain_efficiency: 0.75   # shaft / electrical power [assumption: motor 85 % x ESC 90 %]
  avionics_power: 25.0          # W [assumption: FC, Jetson-class computer, cameras]
  # Open-circuit voltage per cell against state of charge [typical LiPo discharge table at rest,
  # e.g. the widely used RC LiPo SoC chart; assumption for our pack]
  soc: [0.00, 0.05, 0.10, 0.15, 0.20, 0.25, 0.30, 0.35, 0.40, 0.45, 0.50,
        0.55, 0.60, 0.65, 0.70, 0.75, 0.80, 0.85, 0.90, 0.95, 1.00]
  ocv_per_cell: [3.27, 3.61, 3.69, 3.71, 3.73, 3.75, 3.77, 3.79, 3.80, 3.82, 3.84,
                 3.85, 3.87, 3.91, 3.95, 3.98, 4.02, 4.08, 4.11, 4.15, 4.20]

aero:
  air_density: 1.2              # kg/m^3 [ISA, indoor]
  drag_area: [0.12, 0.12, 0.30]  # m^2, Cd * A per body axis [assumption: frame, arm, battery]

autopilot:                      # emulated DJI flight controller (inner loop + mixer)
  max_tilt_deg: 35              # [DJI OSDK attitude control limit; paper]
  max_yaw_rate_deg: 150         # [DJI OSDK; paper]
  attitude_kp: [5.0, 5.0, 3.0]  # 1/s [assumption: tuned here for ~5 rad/s attitude bandwidth]
  rate_kp: [14.0, 14.0, 6.0]    # 1/s [assumption: rate loop crossover well below the 1/tau_up motor pole]
  rate_ki: [10.0, 10.0, 2.0]    # 1/s^2 [assumption]
  rate_kd: [0.0, 0.0, 0.0]
  integrator_limit: 3.0         # rad [assumption]
  # The rate loop's inertia is the empty vehicle's (computed from the parts): the FC knows nothing
  # of a payload, so a grasped apple shows up as a disturbance.

jaw:                            # gripper at the end of the arm
  jaw_center: [0.84, 0.0, -0.05]  # m, body [paper: 0.84 m arm along the roll axis; z assumption]
  stroke_max: 0.10              # m [paper: 10 cm stroke; Actuonix P16-100]
  speed: 0.040                  # m/s [datasheet Actuonix P16 22:1: 46 mm/s no load, ~40 mm/s loaded]
  feedback_v_min: 0.0           # V [datasheet P16-P: potentiometer, 0 V retracted...]
  feedback_v_max: 3.3           # V [... to the reference voltage extended; 3.3 V reference assumed]
  adc_bits: 10                  # [assumption: microcontroller ADC]
  feedback_noise: 0.005         # V RMS [assumption]
  feedback_rate_hz: 50          # [assumption]
  jaw_open_radius: 0.09         # m, fingertip circle at stroke 0 [assumption: opens for a 6 cm apple]
  jaw_closed_radius: 0.012      # m, at full stroke [assumption]
  finger_length: 0.08           # m [assumption: three fingers, cavity centred mid-finger]
  full_capture_offset: 0.03     # m, apple centre within this of the jaw centre = in the cavity [assumption]
  grip_force_full: 40.0         # N [assumption: enclosing grasp holds beyond the detach force]
  grip_force_partial: 12.0      # N [assumption: fingertips still beat the detach force (paper counts
                                #   a partial grasp as a success) but slip under a harder pull]
  release_margin: 0.005         # m [assumption]
  trellis_stiffness: 3000       # N/m [assumption: wooden batten + rig frame compliance]
  trellis_damping: 60           # N s/m [assumption]

ground:                         # landing gear
  feet:                         # m, body [assumption: skids under a 0.45 m tall frame]
    - [0.22, 0.22, -0.33]
    - [0.22, -0.22, -0.33]
    - [-0.22, 0.22, -0.33]
    - [-0.22, -0.22, -0.33]
  stiffness: 20000              # N/m per foot [assumption]
  damping: 300                  # N s/m per foot [assumption]
  friction: 0.6                 # [assumption: rubber on floor mat]
  friction_damping: 200         # N s/m [assumption: regularised Coulomb]

imu_position: [0.0, 0.0, 0.0]   # m, body [assumption: FC at the rotor centroid]
