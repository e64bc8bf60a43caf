#include "bt_core/type_info.hpp"

#include <cxxabi.h>

#include <chrono>
#include <cstdlib>
#include <regex>
#include <string_view>

namespace dronebee::bt {

std::string demangle(const char* mangled) {
  int status = 0;
  char* out = abi::__cxa_demangle(mangled, nullptr, nullptr, &status);
  std::string name = (status == 0 && out) ? out : mangled;
  std::free(out);
  // Groot2 and humans read "std::string", not the libstdc++ spelling.
  const std::string long_string = "std::__cxx11::basic_string<char, std::char_traits<char>, std::allocator<char> >";
  for (std::size_t pos; (pos = name.find(long_string)) != std::string::npos;)
    name.replace(pos, long_string.size(), "std::string");
  // ... and "std::vector<double>", not "std::vector<double, std::allocator<double> >".
  static const std::regex default_allocator(R"(, std::allocator<((?:[^<>]|<[^<>]*>)*)> >)");
  name = std::regex_replace(name, default_allocator, ">");
  return name;
}

std::string btcppTypeName(std::type_index type) {
  if (type == typeid(std::string)) return "std::string";
  if (type == typeid(std::string_view)) return "std::string_view";
  if (type == typeid(std::chrono::seconds)) return "std::chrono::seconds";
  if (type == typeid(std::chrono::milliseconds)) return "std::chrono::milliseconds";
  if (type == typeid(std::chrono::microseconds)) return "std::chrono::microseconds";
  // our NodeStatus stands for BT.CPP's in every model (Precondition's `else`, the Loops' `if_empty`)
  if (type == typeid(NodeStatus)) return "BT::NodeStatus";
  int status = 0;
  char* out = abi::__cxa_demangle(type.name(), nullptr, nullptr, &status);
  std::string name = (status == 0 && out) ? out : type.name();
  std::free(out);
  return name;
}

namespace detail {
void throwScriptType(const ScriptValue& v, const std::string& target) {
  throw RuntimeError(std::string("cannot assign a value of type ") + v.typeName() + " (" + v.toText() +
                     ") to an entry of type " + target +
                     (v.isNumber() ? " (not of that type, or out of its range)" : ""));
}
}  // namespace detail

}  // namespace dronebee::bt
