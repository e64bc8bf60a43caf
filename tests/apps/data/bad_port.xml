<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Sleep msec="10"/>
      <Sleep msecs="10"/>
    </Sequence>
  </BehaviorTree>
</root>
