# One blackboard write (value as text, the way ports read it).
time stamp
uint64 tick
uint64 sequence        # the entry's write counter
string key
string type
string value
