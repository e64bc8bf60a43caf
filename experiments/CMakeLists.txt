# dronebee_experiments: every experiment behind `dronebee experiment ...`, in one library, one
# sub-folder each, run in the simulator and scored against its ground truth:
#   control/     hover, force pulses, grasp and attach transients, per-axis servoing (TMAF vs DA)
#   harvest/     the paper's Exp-1/2/3 and seeded campaigns (whole missions), Exp "servo"
#   perception/  detector AP, centroid and instance-map errors; COCO box AP and photo folders
#                (`dronebee detect`)
#   report/      what they share to write results (SVG plots)
# A library, not a benchmark, so the CLI has them in every build.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)  # photos for the detector (perception/image_files.cpp)
find_package(nlohmann_json 3 REQUIRED)  # reading --jsonl parts back (harvest/trial_json.cpp), COCO files (perception/coco_json.cpp)
dronebee_library(dronebee_experiments
  SOURCES
    report/svg_plot.cpp
    control/closed_loop.cpp
    control/control_experiments.cpp
    control/control_report.cpp
    harvest/harvest_experiments.cpp
    harvest/trial_json.cpp
    harvest/campaign_shards.cpp
    harvest/servo_experiment.cpp
    perception/coco_evaluation.cpp
    perception/coco_json.cpp
    perception/detection_metrics.cpp
    perception/image_files.cpp
    perception/perception_experiment.cpp
    perception/perception_report.cpp
  PUBLIC_LIBS dronebee_runtime_sim dronebee_control dronebee_estimation dronebee_perception dronebee_sim
  PRIVATE_LIBS dronebee_actions nlohmann_json::nlohmann_json ${OpenCV_LIBS})
