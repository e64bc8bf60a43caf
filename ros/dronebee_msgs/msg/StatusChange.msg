# One node's status change, stamped with the clock reading of the tick (sim time in simulation).
uint8 IDLE=0
uint8 RUNNING=1
uint8 SUCCESS=2
uint8 FAILURE=3
uint8 SKIPPED=4
time stamp
uint64 tick
uint16 uid
string path
string id              # registration ID (node type)
string name
uint8 previous
uint8 current
