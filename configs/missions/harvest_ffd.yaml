# The harvest mission with the learned FFD detector (`dronebee run --config configs/missions/harvest_ffd.yaml`).
# Paths are relative to the repository root (or to this file's folder).
vehicle: configs/vehicle/drone_bee.yaml
world: configs/worlds/nominal.yaml
sensors: configs/sensors/default.yaml
controller: configs/control/flight_controller.yaml
estimator: configs/estimation/ekf.yaml
tree: trees/harvest.xml
detector: ffd              # the learned FFD (perception/models/ffd_apple.pt); harvest_sim.yaml flies the colour detector
seed: 1
rates:
  tick_hz: 50              # behavior tree
  control_hz: 100          # flight controller and state estimate read-out
localization: slam_like_pose_sensor   # the simulator's stand-in for stereo SLAM (see sim/pose_sensor.hpp)
stereo_images: false       # rendered only when a stereo SLAM consumes them
battery_soc: 1.0           # start charge, 0..1 (the paper's "50 % battery" case: 0.5)
time_limit_s: 900          # simulated seconds before the run is stopped
kill_switch_at_s: -1       # press the ground station's kill switch at this time (-1: never)
