<root BTCPP_format="4" main_tree_to_execute="Main">
  <TreeNodesModel><SubTree ID="Child"><input_port name="target"/></SubTree></TreeNodesModel>
  <BehaviorTree ID="Main">
    <ReactiveSequence>
      <ScriptCondition code="battery > 25"/>
      <Parallel success_count="-1" failure_count="1">
        <SubTree ID="Child" target="{goal}" _autoremap="true"/>
        <Timeout msec="500"><Act n="{n}" out="{out}"/></Timeout>
      </Parallel>
    </ReactiveSequence>
  </BehaviorTree>
  <BehaviorTree ID="Child">
    <Switch2 variable="{target}" case_1="1" case_2="2">
      <Act n="3" _skipIf="!ok" _onSuccess="done := true"/>
      <LoopInt queue="1;2;3" value="{v}"><Act n="{v}"/></LoopInt>
      <Precondition if="x == 1" else="SKIPPED"><Sleep msec="10"/></Precondition>
    </Switch2>
  </BehaviorTree>
</root>
