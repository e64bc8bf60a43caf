<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Sleep msec="100"/>
      <ScriptCondition code="false"/>
    </Sequence>
  </BehaviorTree>
</root>
