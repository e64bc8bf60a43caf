# The simulator's ground truth after one control period (dronebee_sim only: a real drone has no
# such topic). dronebee_mission merges it into its report as SimMission does: what the jaw really
# held when Grasp finished, the apples in the rig, delivered and dropped, the energy drawn.
time stamp               # simulated time of the state
string grasp             # what the jaw holds now: "full", "partial", "trellis", "none"
int32 grasp_apple        # ground-truth id of the apple in the jaw, -1: none
string miss              # the jaw against the nearest hanging apple, body frame (text)
uint32 apples_in_world
uint32 delivered
uint32 dropped
float64 energy_wh        # drawn since the start: battery V * I over each period
float64 battery_start    # state of charge 0..1 at the start
float64 battery_end      # state of charge now
string crash             # non-empty: the vehicle crashed ("crash: ...")
