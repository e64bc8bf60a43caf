# The rig search: the camera's view model, the coverage of the region, next-best viewpoints.
dronebee_gtest(test_planning SOURCES test_rig_search.cpp LIBS dronebee_planning LABELS unit)
