#include "ros/nodes/truth_msg.hpp"

#include "ros/msg_conversions.hpp"

namespace dronebee::ros {

dronebee_msgs::SimTruth toMsg(const runtime::PeriodTruth& t) {
  dronebee_msgs::SimTruth m;
  m.stamp = toRosTime(t.stamp);
  m.grasp = t.grasp;
  m.grasp_apple = t.grasp_apple;
  m.miss = t.miss;
  for (const auto& a : t.apples) {
    m.apple_status.push_back(static_cast<std::uint8_t>(a.status));
    m.apple_x.push_back(a.center.x());
    m.apple_y.push_back(a.center.y());
    m.apple_z.push_back(a.center.z());
  }
  m.energy_wh = t.energy_wh;
  m.battery_start = t.battery_start;
  m.battery_end = t.battery_end;
  m.crash = t.crash;
  return m;
}

runtime::PeriodTruth fromMsg(const dronebee_msgs::SimTruth& m) {
  runtime::PeriodTruth t;
  t.stamp = fromRosTime(m.stamp);
  t.grasp = m.grasp;
  t.grasp_apple = m.grasp_apple;
  t.miss = m.miss;
  for (std::size_t i = 0;
       i < m.apple_status.size() && i < m.apple_x.size() && i < m.apple_y.size() && i < m.apple_z.size(); ++i)
    t.apples.push_back(runtime::AppleState{static_cast<services::AppleStatus>(m.apple_status[i]),
                                           Eigen::Vector3d(m.apple_x[i], m.apple_y[i], m.apple_z[i])});
  t.energy_wh = m.energy_wh;
  t.battery_start = m.battery_start;
  t.battery_end = m.battery_end;
  t.crash = m.crash;
  return t;
}

}  // namespace dronebee::ros
