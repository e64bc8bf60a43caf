find_package(tinyxml2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# The behavior-tree engine. Knows nothing of drones or ROS (see ARCHITECTURE.md).
dronebee_library(dronebee_bt
  SOURCES
    clock.cpp
    status.cpp
    convert.cpp
    script_value.cpp
    type_info.cpp
    blackboard.cpp
    ports.cpp
    tree_node.cpp
    tree.cpp
    factory.cpp
    tree_builder.cpp
    builtin_nodes.cpp
    mocks.cpp
    mock_node.cpp
    xml/tree_library.cpp
    script/lexer.cpp
    script/parser.cpp
    script/ast.cpp
    controls/sequence_with_memory_node.cpp
    controls/parallel_node.cpp
    controls/parallel_all_node.cpp
    controls/if_then_else_node.cpp
    controls/switch_node.cpp
    controls/try_catch_node.cpp
    decorators/simple_decorators.cpp
    decorators/repeat_node.cpp
    decorators/timing_decorators.cpp
    decorators/run_once_node.cpp
    decorators/precondition_node.cpp
    decorators/entry_updated_decorator.cpp
    actions/builtin_actions.cpp
    actions/was_entry_updated_node.cpp
    actions/unset_blackboard_node.cpp
    loggers/transition_recorder.cpp
    loggers/console_logger.cpp
    loggers/jsonl_trace_logger.cpp
    model_export.cpp
    tree_printer.cpp
  PRIVATE_LIBS tinyxml2::tinyxml2 nlohmann_json::nlohmann_json)
