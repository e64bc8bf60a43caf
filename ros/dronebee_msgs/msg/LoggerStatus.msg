# Logger health, written when the recorder closes (and published every second of clock time).
time stamp
uint64 enqueued        # records accepted by the queue
uint64 written         # records handed to the bag / topics
uint64 dropped         # records refused because the queue was full
uint64 queue_capacity
uint64 queue_high_water
