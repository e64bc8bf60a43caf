# End of one control period on the mission side (lockstep with dronebee_sim): published after the
# period's AttitudeCommand and gripper commands, so the simulator knows it has all of them.
# Free-running, the mission publishes only the last one (done), which stops a free simulator.
time stamp               # the period's start (sim time), equal to the SimStep it answers
uint32 gripper_commands  # std_msgs/Float64 messages published on the gripper command topic this period
uint8 tree_status        # StatusChange constants: root status after this period's tick
bool done                # the mission is over (report published): the simulator stops
