#include "bt_core/loggers/jsonl_trace_logger.hpp"

#include <cstdio>

#include "bt_core/tree_node.hpp"

namespace dronebee::bt {

std::string jsonQuote(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

void JsonlTraceLogger::onStatusChange(const StatusChange& c) {
  char t[32];
  std::snprintf(t, sizeof t, "%.9f", toSeconds(c.stamp));
  out_ << "{\"t\":" << t << ",\"t_ns\":" << c.stamp << ",\"tick\":" << c.tick << ",\"uid\":" << c.node.uid()
       << ",\"path\":" << jsonQuote(c.node.path()) << ",\"id\":" << jsonQuote(c.node.registrationId()) << ",\"prev\":\""
       << toString(c.previous) << "\",\"status\":\"" << toString(c.current) << "\"";
  // A leaf that fails says why in the trace too (the report's attempts carry the first one only).
  if (c.current == NodeStatus::FAILURE)
    if (const std::string why = c.node.failureReason(); !why.empty()) out_ << ",\"why\":" << jsonQuote(why);
  out_ << "}\n";
  ++lines_;
}

void JsonlTraceLogger::onTickEnd(std::uint64_t, Nanoseconds, NodeStatus) {
  out_.flush();
}

}  // namespace dronebee::bt
