#include "bt_core/type_info.hpp"

#include <cxxabi.h>

#include <cstdlib>
#include <regex>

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

namespace detail {
void throwScriptType(const ScriptValue& v, const std::string& target) {
  throw RuntimeError(std::string("cannot assign a value of type ") + v.typeName() + " (" +
                     v.toText() + ") to an entry of type " + target);
}
}  // namespace detail

}  // namespace dronebee::bt
