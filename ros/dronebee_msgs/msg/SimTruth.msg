# The simulator's ground truth after one control period (dronebee_sim only: a real drone has no
# such topic). dronebee_mission follows it into the truth half of its report, as SimMission does
# (runtime/mission_truth.hpp): what the jaw held when Grasp finished, where every apple is, the
# energy drawn, a crash.
time stamp               # simulated time of the state
string grasp             # what the jaw holds now: "full", "partial", "trellis", "none"
int32 grasp_apple        # ground-truth id of the apple in the jaw, -1: none
string miss              # the jaw against the nearest hanging apple, body frame (text)
uint8[] apple_status     # per apple id: 0 on its stem, 1 gripped, 2 harvested, 3 delivered, 4 dropped
float64[] apple_x        # per apple id: centre, world ENU, m
float64[] apple_y
float64[] apple_z
float64 energy_wh        # drawn since the start: battery V * I over each period
float64 battery_start    # state of charge 0..1 at the start
float64 battery_end      # state of charge now
string crash             # non-empty: the vehicle crashed ("crash: ...")
