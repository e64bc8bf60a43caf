# The detector's output for one RGB image (header.stamp = the image's capture time).
std_msgs/Header header
string detector          # "color", "ffd"
FruitDetection[] detections
