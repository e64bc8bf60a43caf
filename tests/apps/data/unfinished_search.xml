<?xml version="1.0"?>
<!-- A tree that begins the rig search and then succeeds without flying it: `dronebee run` must
     not call that a success (exit 1, "the mission ended before the rig search did"). -->
<root BTCPP_format="4" main_tree_to_execute="T">
  <BehaviorTree ID="T">
    <Sequence>
      <Timeout msec="10000">
        <RetryUntilSuccessful num_attempts="-1">
          <LocalizationHealthy/>
        </RetryUntilSuccessful>
      </Timeout>
      <NextViewpoint/>
    </Sequence>
  </BehaviorTree>
</root>
