# The mission's end (latched): the harvest summary `dronebee run` prints and its --json report.
std_msgs/Header header
string outcome           # "SUCCESS", "FAILURE", "time limit", "crash: ..."
string summary           # the text of the harvest summary
string json              # MissionReport::toJson()
