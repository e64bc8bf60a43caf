dronebee_gtest(test_bt_core
  SOURCES
    test_controls.cpp
    test_decorators.cpp
    test_leaves_and_scripts.cpp
    test_ports_and_blackboard.cpp
    test_blackboard_updates.cpp
    test_subtrees_and_xml.cpp
    test_observers_and_mocks.cpp
    test_harvest_tree.cpp
    test_hardening.cpp
  LIBS dronebee_bt
  LABELS bt_core conformance)
