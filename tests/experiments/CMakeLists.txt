# The experiments' campaign machinery (experiments/harvest/campaign_shards.*): shards, the
# lossless --jsonl round trip, resume. No flight in test_campaign_shards; test_campaign_merge
# flies a few short missions whole and in three shards and compares the summaries.
find_package(nlohmann_json 3 REQUIRED)  # the test reads MissionReport::toJson() to compare keys
dronebee_gtest(test_campaign_shards SOURCES test_campaign_shards.cpp
  LIBS dronebee_experiments nlohmann_json::nlohmann_json LABELS unit)
dronebee_gtest(test_campaign_merge SOURCES test_campaign_merge.cpp LIBS dronebee_experiments LABELS integration)
# COCO box AP and its files (experiments/perception/coco_*): hand-made cases and a random one
# scored by ../shared/tools/coco_ap.py, from tests/data/coco/.
dronebee_gtest(test_coco_evaluation SOURCES test_coco_evaluation.cpp LIBS dronebee_experiments LABELS unit)
