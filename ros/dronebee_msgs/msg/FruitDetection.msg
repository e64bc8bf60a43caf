# One apple in one image (pixel boxes follow OpenCV, bounds inclusive; see services/fruit_detector.hpp).
int32 x_min
int32 y_min
int32 x_max
int32 y_max
float64 confidence
float64 center_x         # outline circle, px (radius_px <= 0: none)
float64 center_y
float64 radius_px
