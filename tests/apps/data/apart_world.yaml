# nominal.yaml with apples 5 m apart: one fits (tests/apps: fewer apples than asked is an error).
# The paper's indoor harvesting rig (Kumar & Behera, RA-L 2024, Sec. VI "paper" below): a skeleton
# 1.50 m tall with a wooden trellis wrapped in artificial leaves, a harvesting region that begins
# 0.80 m up and measures 2.20 m x 0.70 m, take-off 1.8 m in front of the rig. World ENU with the
# origin on the floor at the take-off point; the vehicle takes off facing the rig (+x).
name: apart

room:                           # [assumption: a lab bay; textured floor and walls for SLAM]
  x_min: -3.0
  x_max: 4.5
  y_min: -3.5
  y_max: 3.5
  height: 3.0

rig:
  front_x: 1.8                  # m [paper: take-off 1.8 m from the rig]
  width: 2.6                    # m [assumption: skeleton a little wider than the 2.20 m region]
  depth: 0.5                    # m [assumption]
  height: 1.5                   # m [paper: 1.50 m]
  post_size: 0.04               # m [assumption: 40 mm aluminium extrusion]
  trellis_bottom: 0.30          # m [assumption]
  batten_width: 0.025           # m [assumption: garden trellis laths]
  batten_thickness: 0.012       # m [assumption]
  batten_spacing: 0.20          # m [assumption]
  leaf_count: 700               # [assumption: "wrapped in artificial leaves"]
  leaf_length: 0.09             # m [assumption: artificial apple leaves]
  leaf_width: 0.045             # m
  region_bottom: 0.80           # m [paper]
  region_width: 2.20            # m [paper]
  region_height: 0.70           # m [paper]

apples:
  count: 12                     # [assumption]
  radius_min: 0.03              # m [paper: 3-6 cm]
  radius_max: 0.06
  mass_min: 0.25                # kg [paper: about 300 g]
  mass_max: 0.35
  min_separation: 5.0           # m surface to surface [assumption]
  edge_bias: 0.0                # 0 uniform, 1 = all near the region's edges
  occluded_fraction: 0.3        # [assumption] apples given leaves in front of them
  stem_length: 0.05             # m [assumption]
  stem_stiffness: 200           # N/m [assumption]
  stem_damping_ratio: 0.08      # [assumption: lightly damped sway]
  detach_force: 8.0             # N [assumption: artificial apples clipped to the trellis]
  standoff: 0.015               # m [assumption]

takeoff: [0.0, 0.0, 0.0]        # m
takeoff_yaw_deg: 0.0
delivery: [0.0, -1.5, 0.0]      # m, a basket beside the take-off point [assumption]
delivery_radius: 0.4            # m

turbulence:                     # Dryden-type gusts on a mean wind [assumption: indoor ventilation]
  enabled: true
  mean_wind: [0.0, 0.0, 0.0]    # m/s
  sigma: [0.20, 0.20, 0.10]     # m/s RMS
  length_scale: [2.0, 2.0, 1.0] # m
  min_airspeed: 0.5             # m/s
  near_trellis_gain: 2.5        # [assumption: own rotor wash recirculating off the trellis]
  near_trellis_decay: 0.6       # m

rotor_wash:                     # drives fruit sway [derived: induced velocity sqrt(T/(2 rho A)) =
  induced_velocity: 6.0         #   sqrt(8.3 N / (2 * 1.2 * 0.114 m^2)) = 5.5 m/s at hover]
  radius: 1.2                   # m [assumption]
  drag_coeff: 0.5               # [sphere]
  fluctuation: 0.4              # [assumption]

force_pulses: []                # scheduled disturbances, e.g.
#  - {start: 10.0, duration: 0.5, magnitude: 15.0, direction: [1, 0, 0], shape: rectangle}
