# End of one tick.
time stamp
uint64 tick
uint8 root_status      # StatusChange constants
uint32 status_changes  # during this tick
uint32 blackboard_writes
uint64 dropped         # records the logger dropped so far (full queue)
