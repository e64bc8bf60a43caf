# The gripper actuator's stroke feedback (P16-P potentiometer), one ADC sample.
std_msgs/Header header
float64 stroke           # m, from the feedback voltage (0 = jaw fully open)
float64 feedback_volts   # V, potentiometer wiper
