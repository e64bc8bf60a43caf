# One call from a leaf into a service (localization, detector, map, flight control, gripper).
time stamp             # clock reading when the call was made
uint64 tick
string service         # e.g. "gripper/close"
string caller          # path of the calling node, empty when unknown
string request         # text
string response        # text
bool ok
duration latency
